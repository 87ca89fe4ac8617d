/* Output sections shared by every mdptrack board script (linker/<board>.ld); the .tables
 * section comes from the fragment mdptrack_sections.ld, which integrators use on its own.
 *
 * The board script defines, before INCLUDE-ing this file:
 *   MEMORY regions and the aliases
 *     REGION_FLASH  code, read-only data, .tables, and the load image of .data
 *     REGION_RAM    .data and .bss
 *     REGION_STACK  the main stack (its reserved block is placed first in the region)
 *   mdptrack_stack_size  bytes reserved for the main stack (MSP)
 *
 * There is no heap: no heap section, no `end`/`_end` symbol for an sbrk, and no syscall
 * layer is linked, so anything that calls malloc fails to link.
 */
ENTRY(mdptrack_ResetHandler)
/* The startup object lives in the static library mdptrack_platform: pull it in. */
EXTERN(mdptrack_vector_table mdptrack_ResetHandler)

/* Smallest thread stack reservation any board may choose (the ASSERTs below enforce it),
 * the MPU guard at its bottom (256 bytes, a size-aligned power of two as the MPU needs; it
 * catches any overflow that moves the stack by less than 256 bytes at a time, i.e. every
 * function without a large local buffer, and large buffers are static by house rule), and
 * the exception (MSP) stack for SysTick and the fault handlers. */
mdptrack_stack_min_size = 4K;
mdptrack_stack_guard_size = 256;
mdptrack_handler_stack_size = DEFINED(mdptrack_handler_stack_size) ? mdptrack_handler_stack_size : 1K;

SECTIONS
{
  /* The vector table must sit at the start of the boot region (VTOR reset value / alias). */
  .vectors ORIGIN(REGION_FLASH) :
  {
    KEEP(*(.vectors))
  } > REGION_FLASH

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init))
    KEEP(*(.fini))
    . = ALIGN(4);
  } > REGION_FLASH

  /* Unwind index entries that libgcc helpers may carry (exceptions are off). */
  .ARM.exidx :
  {
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
  } > REGION_FLASH

  /* C++ static constructors, run by the startup code before main. */
  .init_array :
  {
    . = ALIGN(4);
    mdptrack_init_array_start = .;
    KEEP(*(.preinit_array))
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    mdptrack_init_array_end = .;
  } > REGION_FLASH

  /* Flash-resident tables: the .tables fragment (mdptrack_sections.ld). */
  INCLUDE mdptrack_sections.ld

  /* The stacks, at the bottom of REGION_STACK:
   *   mdptrack_stack_bottom .. mdptrack_stack_top: the thread stack (PSP), where main() and
   *     everything it calls run. Its lowest mdptrack_stack_guard_size bytes are an MPU
   *     no-access guard, so an overflow faults (MemManage) at the guard instead of running
   *     off the bottom of the region (or into .data/.bss).
   *   mdptrack_handler_stack_bottom .. _top: the exception stack (MSP, the reset value in
   *     the vector table): the fault handlers still have a valid stack after a thread stack
   *     overflow, so they can report it. */
  .stack (NOLOAD) : ALIGN(256)
  {
    mdptrack_stack_bottom = .;
    . = . + mdptrack_stack_size;
    . = ALIGN(8);
    mdptrack_stack_top = .;
    mdptrack_handler_stack_bottom = .;
    . = . + mdptrack_handler_stack_size;
    . = ALIGN(8);
    mdptrack_handler_stack_top = .;
  } > REGION_STACK

  .data : ALIGN(4)
  {
    mdptrack_data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    mdptrack_data_end = .;
  } > REGION_RAM AT > REGION_FLASH
  mdptrack_data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    mdptrack_bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    mdptrack_bss_end = .;
  } > REGION_RAM

  mdptrack_flash_end = LOADADDR(.data) + SIZEOF(.data);

  /* Sections that must never be present in a freestanding image. */
  /DISCARD/ :
  {
    *(.ARM.extab* .gnu.linkonce.armextab.*)
  }

  .ARM.attributes 0 : { KEEP(*(.ARM.attributes)) }
}

ASSERT(mdptrack_flash_end <= ORIGIN(REGION_FLASH) + LENGTH(REGION_FLASH),
       "mdptrack: flash overflow (code + tables + .data image exceed the flash region)")
ASSERT(mdptrack_bss_end <= ORIGIN(REGION_RAM) + LENGTH(REGION_RAM),
       "mdptrack: RAM overflow (.data + .bss exceed the RAM region)")
ASSERT(mdptrack_handler_stack_top <= ORIGIN(REGION_STACK) + LENGTH(REGION_STACK),
       "mdptrack: stack overflow (the stack reservation does not fit its region)")
ASSERT(mdptrack_stack_size >= mdptrack_stack_min_size,
       "mdptrack: too little stack (mdptrack_stack_size below mdptrack_stack_min_size)")
ASSERT(mdptrack_stack_top - mdptrack_stack_bottom >= mdptrack_stack_size,
       "mdptrack: stack reservation truncated")
ASSERT(mdptrack_stack_bottom % mdptrack_stack_guard_size == 0,
       "mdptrack: stack bottom not aligned for its MPU guard region")
