/* A stand-in for Windows' bcryptprimitives.dll, used only to run the win64 test binaries
   under Wine 8 (Debian 12), whose own bcryptprimitives lacks ProcessPrng. Rust's standard
   library calls ProcessPrng for the random keys of its hash maps; every Windows 10 and 11
   has it. This forwards to RtlGenRandom (advapi32's SystemFunction036), which Wine has.
   Nothing of this goes into an FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk))
            return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
