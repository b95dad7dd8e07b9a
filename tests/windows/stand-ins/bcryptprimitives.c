/* Stand-in for bcryptprimitives.dll, for the wine test only (tests/windows/run).
 *
 * Rust's std (1.78 and later) takes its random bytes (HashMap seeds) from ProcessPrng in
 * bcryptprimitives.dll. Real Windows (8 and later; the Rust target needs Windows 10) has
 * that DLL in System32; Wine 8 does not, so the loader refuses the FMU DLLs. This one fills
 * the buffer from RtlGenRandom (advapi32's SystemFunction036, which Wine has). It is only
 * ever placed next to the test driver, never shipped in an FMU. */
#include <windows.h>

/* RtlGenRandom; declared here to stay independent of ntsecapi.h's macro games. */
BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T size)
{
    /* RtlGenRandom takes a ULONG length: fill in chunks. ProcessPrng never fails on
     * Windows (it returns TRUE always), so neither do we short of RtlGenRandom failing. */
    while (size > 0) {
        ULONG n = size > 0x10000000u ? 0x10000000u : (ULONG)size;
        if (!SystemFunction036(data, n))
            return FALSE;
        data += n;
        size -= n;
    }
    return TRUE;
}

BOOL WINAPI DllMain(HINSTANCE instance, DWORD reason, LPVOID reserved)
{
    (void)instance;
    (void)reason;
    (void)reserved;
    return TRUE;
}
