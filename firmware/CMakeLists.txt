# firmware/: Cortex-M firmware for the firmware presets (f405, m3, m7); see README.md.
#   platform/  mdptrack_platform: startup, fault handlers, semihosting console, insn counter
#   apps/      firmware images built with mdptrack_add_firmware (cmake/MdptrackFirmware.cmake)
add_subdirectory(platform)
add_subdirectory(apps)
