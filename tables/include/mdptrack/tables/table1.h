/* The committed Table I policy table (tables/generated/table1.cpp, the paper's Table I model)
 * for C and C++ firmware: CMake target mdptrack::table1.
 *
 * The blob lives in flash, in the input section `.tables` (place it with
 * linker/mdptrack_sections.ld or `KEEP(*(.tables .tables.*))` in your script), 16-byte aligned;
 * mdptrack_tracker_init needs no alignment of it. Pass both values to mdptrack_tracker_init:
 *   mdptrack_tracker_init(&tracker, mdptrack_table1_data(), mdptrack_table1_size(), ...); */
#ifndef MDPTRACK_TABLES_TABLE1_H_
#define MDPTRACK_TABLES_TABLE1_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The first byte of the packed table (lib/table format); valid for the program's lifetime. */
const uint8_t* mdptrack_table1_data(void);

/* The packed table's size in bytes. */
size_t mdptrack_table1_size(void);

#ifdef __cplusplus
}
#endif

#endif /* MDPTRACK_TABLES_TABLE1_H_ */
