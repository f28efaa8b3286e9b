/* Test-only stand-in for bcryptprimitives.dll, for running Windows test binaries under Wine 8.
 *
 * Rust's std (>= 1.78) takes its random bytes from ProcessPrng in bcryptprimitives.dll, which
 * Windows 10 and 11 have and Wine 8 (Debian 12) does not: without it, every Rust program
 * built for x86_64-pc-windows-gnu fails to start under Wine 8. .ci/run builds this file with
 * mingw and puts the DLL beside the test binaries only; the shipped FMU libraries are
 * unchanged and still import the system's bcryptprimitives.dll (`.ci/run` checks that).
 *
 * ProcessPrng fills the buffer from RtlGenRandom (advapi32's SystemFunction036), as Rust's
 * std itself did before 1.78.
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG n = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, n))
            return FALSE;
        data += n;
        length -= n;
    }
    return TRUE;
}
