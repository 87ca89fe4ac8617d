/* The committed default policy table (tables/generated/table_wind.cpp: the paper's Table I
 * model with target speeds up to 20 m/s, the airspeed + 8 m/s, for relative speeds in wind)
 * for C and C++ firmware: CMake target mdptrack::table_wind.
 *
 * The blob lives in flash, in the input section `.tables` (place it with
 * linker/mdptrack_sections.ld or `KEEP(*(.tables .tables.*))` in your script), 16-byte aligned;
 * mdptrack_tracker_init needs no alignment of it. Pass both values to mdptrack_tracker_init:
 *   mdptrack_tracker_init(&tracker, mdptrack_table_wind_data(), mdptrack_table_wind_size(), ...);
 */
#ifndef MDPTRACK_TABLES_TABLE_WIND_H_
#define MDPTRACK_TABLES_TABLE_WIND_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The first byte of the packed table (lib/table format); valid for the program's lifetime. */
const uint8_t* mdptrack_table_wind_data(void);

/* The packed table's size in bytes. */
size_t mdptrack_table_wind_size(void);

#ifdef __cplusplus
}
#endif

#endif /* MDPTRACK_TABLES_TABLE_WIND_H_ */
