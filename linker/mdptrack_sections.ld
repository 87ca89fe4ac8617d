/* The .tables fragment: mdptrack's flash-resident tables (policy tables such as Table I, whose
 * blobs sit in input sections .tables and .tables.<name>) as one output section in flash.
 *
 * Use it inside the SECTIONS command of any GNU ld script, after defining which memory region
 * is flash:
 *     REGION_ALIAS("REGION_FLASH", FLASH);      (before SECTIONS)
 *     SECTIONS { ... INCLUDE mdptrack_sections.ld ... }
 * and link with -L<directory of this file>. The mdptrack board scripts include it through
 * mdptrack_layout.ld.
 *
 * KEEP: a table is reached only through its accessor's address, and --gc-sections must never
 * drop it. ALIGN(32): every generated blob is 16-byte aligned (table::kBlobAlignBytes) and the
 * loader needs no alignment (table::kLoadAlignBytes = 1); 32 also gives each blob set its own
 * Cortex-M7 cache lines. mdptrack_tables_start/_end bound the section.
 */
  .tables : ALIGN(32)
  {
    mdptrack_tables_start = .;
    KEEP(*(.tables .tables.*))
    . = ALIGN(32);
    mdptrack_tables_end = .;
  } > REGION_FLASH
  ASSERT(mdptrack_tables_start % 32 == 0, "mdptrack: .tables is not 32-byte aligned")
