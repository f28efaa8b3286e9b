//! `cablecut workspace`: the map's CSV and its SVG (capacity heat map with the anchors, the
//! workpiece, the path and the s = 1 contour).

use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use cablecut::model::workspace::PointResult;

const FONT: &str = "sans-serif";

/// What the figure shows besides the map.
pub struct Overlay {
    pub title: String,
    pub anchors: Vec<[f64; 2]>,
    /// W1…W6.
    pub w: [[f64; 2]; 6],
    /// Grid size per axis.
    pub n: usize,
}

/// A number for the CSV: `inf`, `nan` or the shortest round-trip decimal.
fn num(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        format!("{v}")
    }
}

/// workspace.csv: one row per grid point.
pub fn csv(points: &[PointResult]) -> String {
    let mut s = String::from(
        "tip_x_m,tip_y_m,feasible,margin_n,capacity,capacity_min,rest_feasible,binding_wire,max_tension_n,regular\n",
    );
    for p in points {
        let lo = p.capacity.range.map_or(f64::NAN, |r| r.0);
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{}",
            num(p.tip.x),
            num(p.tip.y),
            u8::from(p.feasible),
            num(p.margin),
            num(p.capacity.capacity()),
            num(lo),
            u8::from(p.capacity.rest_feasible()),
            if p.regular { (p.binding_wire + 1).to_string() } else { String::new() },
            num(p.max_tension),
            u8::from(p.regular),
        );
    }
    s
}

/// Viridis at five stops, linearly interpolated; `t` in [0, 1].
fn viridis(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] =
        [(68.0, 1.0, 84.0), (59.0, 82.0, 139.0), (33.0, 145.0, 140.0), (94.0, 201.0, 98.0), (253.0, 231.0, 37.0)];
    let t = t.clamp(0.0, 1.0) * 4.0;
    let k = (t.floor() as usize).min(3);
    let f = t - k as f64;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let mix = |x: f64, y: f64| (x + (y - x) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The capacity that takes the top of the colour scale: the largest finite one, at most 10
/// (beyond that the map is about anchors, not cutting).
fn scale_top(points: &[PointResult]) -> f64 {
    let top = points.iter().map(|p| p.capacity.capacity()).filter(|c| c.is_finite()).fold(0.0, f64::max);
    if top > 0.0 { top.min(10.0) } else { 1.0 }
}

/// Segments of the level set capacity = 1 by marching squares on the grid (row-major, `n`
/// per row), with linear interpolation along the cell edges.
fn contour(points: &[PointResult], n: usize, level: f64) -> Vec<[(f64, f64); 2]> {
    let v = |k: usize| {
        let c = points[k].capacity.capacity();
        if c.is_finite() { c - level } else { 1e6 }
    };
    let mut segs = Vec::new();
    for r in 0..n.saturating_sub(1) {
        for c in 0..n - 1 {
            let idx = [r * n + c, r * n + c + 1, (r + 1) * n + c + 1, (r + 1) * n + c];
            let mut cross = Vec::with_capacity(4);
            for e in 0..4 {
                let (a, b) = (idx[e], idx[(e + 1) % 4]);
                let (va, vb) = (v(a), v(b));
                if (va >= 0.0) != (vb >= 0.0) {
                    let f = va / (va - vb);
                    let (pa, pb) = (points[a].tip, points[b].tip);
                    cross.push((pa.x + f * (pb.x - pa.x), pa.y + f * (pb.y - pa.y)));
                }
            }
            if cross.len() >= 2 {
                segs.push([cross[0], cross[1]]);
            }
            if cross.len() == 4 {
                segs.push([cross[2], cross[3]]);
            }
        }
    }
    segs
}

/// workspace.svg.
pub fn svg(points: &[PointResult], o: &Overlay, path: &Path) -> Result<(), Box<dyn Error>> {
    let (x0, x1) = points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.tip.x), a.1.max(p.tip.x)));
    let (y0, y1) = points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.tip.y), a.1.max(p.tip.y)));
    let n = o.n.max(2);
    let (dx, dy) = ((x1 - x0) / (n - 1) as f64, (y1 - y0) / (n - 1) as f64);
    let (px0, px1, py0, py1) = (x0 - dx / 2.0, x1 + dx / 2.0, y0 - dy / 2.0, y1 + dy / 2.0);
    // Equal scales: 640 px for the longer side.
    let plot_w = 760.0;
    let plot_h = (plot_w * (py1 - py0) / (px1 - px0)).clamp(200.0, 1000.0);
    let size = ((plot_w + 90.0 + 230.0) as u32, (plot_h + 130.0) as u32);
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE)?;
    let body = root.titled(&o.title, (FONT, 20).into_font().color(&BLACK))?;
    let (w, _) = body.dim_in_pixel();
    let (area, panel) = body.split_horizontally(w - 230);
    let mut chart = ChartBuilder::on(&area)
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(px0..px1, py0..py1)?;
    chart.configure_mesh().disable_mesh().x_desc("tool tip x (m)").y_desc("tool tip y (m)").draw()?;
    let top = scale_top(points);
    let grey = RGBColor(200, 200, 200);
    let black = RGBColor(0, 0, 0);
    chart.draw_series(points.iter().map(|p| {
        let c = p.capacity.capacity();
        let color = if !p.regular {
            black
        } else if p.capacity.range.is_none() {
            grey
        } else {
            viridis(c / top)
        };
        let (x, y) = (p.tip.x, p.tip.y);
        Rectangle::new([(x - dx / 2.0, y - dy / 2.0), (x + dx / 2.0, y + dy / 2.0)], color.filled())
    }))?;
    // The s = 1 contour.
    let white = RGBColor(255, 255, 255);
    for seg in contour(points, n, 1.0) {
        chart.draw_series(std::iter::once(PathElement::new(seg.to_vec(), white.stroke_width(2))))?;
    }
    // Workpiece surface, the path W5 → W6 and the cut W3 → W4.
    let surface = RGBColor(150, 90, 40);
    let red = RGBColor(220, 30, 30);
    let path_c = RGBColor(255, 140, 0);
    let seg = |a: [f64; 2], b: [f64; 2]| vec![(a[0], a[1]), (b[0], b[1])];
    chart.draw_series(std::iter::once(PathElement::new(seg(o.w[0], o.w[1]), surface.stroke_width(4))))?;
    chart.draw_series(std::iter::once(PathElement::new(seg(o.w[4], o.w[5]), path_c.stroke_width(2))))?;
    chart.draw_series(std::iter::once(PathElement::new(seg(o.w[2], o.w[3]), red.stroke_width(3))))?;
    for (k, a) in o.anchors.iter().enumerate() {
        chart.draw_series(std::iter::once(
            EmptyElement::at((a[0], a[1]))
                + Rectangle::new([(-6, -6), (6, 6)], RGBColor(230, 30, 130).filled())
                + Text::new(format!("A{}", k + 1), (8, -18), (FONT, 14).into_font().color(&BLACK)),
        ))?;
    }
    // Legend and colour bar.
    let text = (FONT, 14).into_font().color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center));
    let (bx, by, bh) = (16i32, 60i32, 240i32);
    panel.draw(&Text::new("capacity s*", (bx, by - 25), text.clone()))?;
    for k in 0..bh {
        let t = 1.0 - k as f64 / bh as f64;
        panel.draw(&Rectangle::new([(bx, by + k), (bx + 22, by + k + 1)], viridis(t).filled()))?;
    }
    for k in 0..=4 {
        let v = top * (1.0 - k as f64 / 4.0);
        let yy = by + bh * k / 4;
        let label = if k == 0 && top >= 10.0 { format!("≥ {v:.0}") } else { format!("{v:.2}") };
        panel.draw(&Text::new(label, (bx + 30, yy), text.clone()))?;
    }
    let mut y = by + bh + 30;
    let mut entry = |glyph: &dyn Fn(i32) -> Result<(), Box<dyn Error>>, label: &str| -> Result<(), Box<dyn Error>> {
        glyph(y)?;
        panel.draw(&Text::new(label.to_string(), (bx + 34, y), text.clone()))?;
        y += 24;
        Ok(())
    };
    let pr = &panel;
    let line = |c: RGBColor, w: u32| {
        move |y: i32| -> Result<(), Box<dyn Error>> {
            pr.draw(&PathElement::new(vec![(bx, y), (bx + 26, y)], c.stroke_width(w)))?;
            Ok(())
        }
    };
    let fill = |c: RGBColor| {
        move |y: i32| -> Result<(), Box<dyn Error>> {
            pr.draw(&Rectangle::new([(bx, y - 7), (bx + 26, y + 7)], c.filled()))?;
            Ok(())
        }
    };
    let contour_glyph = |y: i32| -> Result<(), Box<dyn Error>> {
        fill(viridis(0.3))(y)?;
        line(white, 2)(y)
    };
    entry(&contour_glyph, "s = 1 contour")?;
    entry(&fill(grey), "no s ≥ 0 feasible")?;
    entry(&fill(black), "singular / zero-length wire")?;
    entry(&line(surface, 4), "surface W1–W2")?;
    entry(&line(path_c, 2), "path W5 → W6")?;
    entry(&line(red, 3), "cut W3 → W4")?;
    entry(&fill(RGBColor(230, 30, 130)), "anchors")?;
    root.present()?;
    Ok(())
}
