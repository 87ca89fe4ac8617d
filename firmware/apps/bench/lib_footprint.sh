#!/usr/bin/env bash
# Footprint of lib/ inside a linked image, from its linker map (after --gc-sections):
#   lib_flash_bytes: .text, .rodata and .data images of input sections from libmdptrack.a;
#   lib_static_ram_bytes: .data and .bss of libmdptrack.a itself (lib/ keeps no globals);
#   tracker_object_bytes: the Tracker instance the integrator places in static storage
#                         (symbol g_tracker of the guide app, from nm -S);
#   lib_ram_bytes: lib_static_ram_bytes + tracker_object_bytes.
# Usage: lib_footprint.sh <image.elf> (reads <image.elf>.map next to it).
set -euo pipefail
elf=$1
map="$elf.map"
[ -f "$map" ] || { echo "lib_footprint: no map file $map" >&2; exit 1; }
# Input-section lines: " .text.name  0xADDR  0xSIZE  path/libmdptrack.a(obj)", where a long
# section name puts the address, size and file on the next line.
entries=$(awk '
  /^ \.(text|rodata|data|bss)/ {
    sec = $1
    if (NF >= 4) { print sec, $3, $4; sec = "" }
    next
  }
  sec != "" && /^ +0x[0-9a-f]+ +0x[0-9a-f]+ / { print sec, $2, $3 }
  { sec = "" }' "$map" | grep 'libmdptrack\.a(' || true)
flash=0
ram=0
while read -r sec size _; do
  [ -n "$sec" ] || continue
  bytes=$((size))
  case "$sec" in
    .text* | .rodata*) flash=$((flash + bytes)) ;;
    .data*) flash=$((flash + bytes)); ram=$((ram + bytes)) ;;
    .bss*) ram=$((ram + bytes)) ;;
  esac
done <<<"$entries"
[ "$flash" -gt 0 ] || { echo "lib_footprint: no libmdptrack.a sections in $map" >&2; exit 1; }
tracker_hex=$(arm-none-eabi-nm -S -C "$elf" | awk '/g_tracker$/ && !done {print $2; done = 1}')
[ -n "$tracker_hex" ] || { echo "lib_footprint: no g_tracker symbol in $elf" >&2; exit 1; }
tracker=$((16#$tracker_hex))
echo "lib_flash_bytes: $flash"
echo "lib_static_ram_bytes: $ram"
echo "tracker_object_bytes: $tracker"
echo "lib_ram_bytes: $((ram + tracker))"
