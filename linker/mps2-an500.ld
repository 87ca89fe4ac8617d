/* Cortex-M7 (qemu-system-arm -M mps2-an500, ARM AN500 FPGA image).
 * Memory map as QEMU 7.2 models it (hw/arm/mps2.c):
 *   0x00000000 .. 0x003fffff  ZBT SSRAM1, 4 MiB: the boot region (VTOR = 0), used as "flash"
 *                             (QEMU -kernel loads the ELF image into it)
 *   0x20000000 .. 0x203fffff  ZBT SSRAM2&3, 4 MiB: data RAM
 * The mirrors at 0x00400000 and 0x20400000 and the PSRAM are not used.
 *
 * The stack sits at the bottom of the data RAM, below .data/.bss, so an overflow leaves the
 * RAM region instead of corrupting static data (QEMU maps 0x01010000..0x1fffffff as an
 * unimplemented device: writes there are ignored, not faulted, so on this machine the link
 * ASSERT on the reservation is the guard).
 */
MEMORY
{
  SSRAM1  (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  SSRAM23 (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
REGION_ALIAS("REGION_FLASH", SSRAM1);
REGION_ALIAS("REGION_RAM", SSRAM23);
REGION_ALIAS("REGION_STACK", SSRAM23);

/* Override at link time with -Wl,--defsym=mdptrack_stack_size=<bytes>. */
mdptrack_stack_size = DEFINED(mdptrack_stack_size) ? mdptrack_stack_size : 8K;

INCLUDE mdptrack_layout.ld
