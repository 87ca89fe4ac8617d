/* STM32F405 (real flight controllers; qemu-system-arm -M netduinoplus2).
 *   1 MiB flash at 0x08000000 (aliased at 0 at boot, so the vector table at its start is the
 *   reset vector table), 128 KiB SRAM at 0x20000000, 64 KiB CCM at 0x10000000.
 *
 * Stack placement: at the bottom of SRAM (0x20000000 .. 0x20000000 + stack size), below
 * .data/.bss. A stack overflow then runs below 0x20000000 into the reserved address space
 * (unmapped in QEMU, reserved on the chip) and faults at once instead of silently
 * overwriting static data, as a stack at the top of RAM growing down into .bss would.
 * CCM would be the natural home for a stack (CPU-only, no DMA, and an overflow below
 * 0x10000000 faults too), but QEMU 7.2's netduinoplus2 does not model CCM (`info mtree`
 * shows flash, the 0x20000000 SRAM and peripherals only): a stack there locks the emulated
 * CPU up at the first push. So CCM is declared but nothing is placed in it.
 */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
  SRAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
  CCM   (rw)  : ORIGIN = 0x10000000, LENGTH = 64K
}
REGION_ALIAS("REGION_FLASH", FLASH);
REGION_ALIAS("REGION_RAM", SRAM);
REGION_ALIAS("REGION_STACK", SRAM);

/* Override at link time with -Wl,--defsym=mdptrack_stack_size=<bytes>. */
mdptrack_stack_size = DEFINED(mdptrack_stack_size) ? mdptrack_stack_size : 8K;

INCLUDE mdptrack_layout.ld
