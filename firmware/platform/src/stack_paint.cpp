// Stack painting and the image's footprint, from the linker script's symbols
// (linker/mdptrack_layout.ld): the benchmarks' shared measurements.
#include <cstdint>

#include "mdptrack/platform/platform.hpp"

extern "C" {
extern const std::uint8_t mdptrack_vector_table[];
extern const std::uint8_t mdptrack_flash_end[];
extern const std::uint8_t mdptrack_data_start[];
extern const std::uint8_t mdptrack_bss_end[];
extern const std::uint8_t mdptrack_stack_bottom[];
extern const std::uint8_t mdptrack_handler_stack_top[];
extern const std::uint8_t mdptrack_stack_guard_size[];  // absolute symbol: its address is the size
}

namespace mdptrack::platform {

namespace {

constexpr std::uint32_t kPaint = 0xC0FFEE55U;

std::uintptr_t Address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

// Lowest usable word of the thread stack: the top of its MPU guard.
std::uintptr_t StackFloor() {
  return Address(mdptrack_stack_bottom) + Address(mdptrack_stack_guard_size);
}

}  // namespace

[[gnu::noinline]] std::uintptr_t StackPointer() {
  std::uintptr_t sp = 0;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

[[gnu::noinline]] StackPaint PaintStack(std::uintptr_t base_sp) {
  const std::uintptr_t top = (StackPointer() - 64U) & ~std::uintptr_t{3};
  for (std::uintptr_t p = StackFloor(); p < top; p += 4U) {  // <= stack size / 4 words.
    *reinterpret_cast<std::uint32_t*>(p) = kPaint;
  }
  return {base_sp, top};
}

std::uint32_t StackUsedBytes(const StackPaint& paint) {
  std::uintptr_t lowest = paint.painted_top;
  for (std::uintptr_t p = StackFloor(); p < paint.painted_top; p += 4U) {
    if (*reinterpret_cast<const std::uint32_t*>(p) != kPaint) {
      lowest = p;
      break;
    }
  }
  return static_cast<std::uint32_t>(paint.base_sp - lowest);
}

std::uint32_t StackRoomBytes(std::uintptr_t sp) {
  return static_cast<std::uint32_t>(sp - StackFloor());
}

ImageFootprint ImageFootprintBytes() {
  return {static_cast<std::uint32_t>(Address(mdptrack_flash_end) - Address(mdptrack_vector_table)),
          static_cast<std::uint32_t>(Address(mdptrack_bss_end) - Address(mdptrack_data_start)),
          static_cast<std::uint32_t>(Address(mdptrack_handler_stack_top) -
                                     Address(mdptrack_stack_bottom))};
}

}  // namespace mdptrack::platform
