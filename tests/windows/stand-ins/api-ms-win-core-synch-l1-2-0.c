/* Stand-in for the API set api-ms-win-core-synch-l1-2-0.dll, for the wine test only
 * (tests/windows/run).
 *
 * Rust's std imports WaitOnAddress, WakeByAddressSingle and WakeByAddressAll (its Mutex,
 * Condvar, Once and thread parking) from this API set. Real Windows (8 and later) resolves
 * the name through its API set schema to kernelbase.dll. So does Wine 8.0 as installed
 * here (Debian 8.0~repack-4: its apisetschema.dll maps api-ms-win-core-synch-l1-2-* to
 * kernelbase.dll; WINEDEBUG=+module shows 'found L"kernelbase.dll" for
 * L"api-ms-win-core-synch-l1-2-0.dll"'), and an API set name is resolved before any folder
 * is searched, so this file is not loaded there. It is kept for a Wine whose schema lacks
 * the entry: Wine's kernelbase.dll implements the three functions (on ntdll's
 * RtlWaitOnAddress, not in kernel32), so this DLL only forwards to them. The forwarders
 * are in api-ms-win-core-synch-l1-2-0.def; this file is the (empty) body of the DLL. It is
 * only ever placed next to the test driver, never shipped in an FMU. */
#include <windows.h>

BOOL WINAPI DllMain(HINSTANCE instance, DWORD reason, LPVOID reserved)
{
    (void)instance;
    (void)reason;
    (void)reserved;
    return TRUE;
}
