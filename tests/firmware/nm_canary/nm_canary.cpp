// nm guard canary: deliberately breaks the freestanding rules (heap call, operator new and
// delete, float arithmetic) so that the guard's test on it must fail. Never linked into
// firmware.
#include <cstddef>
#include <cstdlib>

/// Allocates from the heap (references malloc).
void* CanaryAllocate(std::size_t size_bytes) { return std::malloc(size_bytes); }

/// Allocates with operator new (references _Znwj).
int* CanaryNew(int value) { return new int(value); }

/// Frees with operator delete (references _ZdlPvj, the sized delete).
void CanaryDelete(int* boxed) { delete boxed; }

/// Float arithmetic: under -mfloat-abi=soft a call to __aeabi_fmul, under -mfloat-abi=hard
/// one vmul.f32 instruction.
float CanaryScale(float value, float gain) { return value * gain; }
