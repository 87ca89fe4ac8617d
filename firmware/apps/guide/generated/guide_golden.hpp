// GENERATED FILE, DO NOT EDIT. Made by `build/host/bin/guide_golden_gen > firmware/apps/guide/generated/guide_golden.hpp` (host_tools/gen/guide_golden_gen.cpp)
// from config tables/configs/table_wind.json and table tables/generated/table_wind.bin (61314 bytes, model hash 0x85be0e09b0ee334f, CRC-32 0xeca67e5b).
#pragma once

#include "guide_selftest.hpp"

namespace mdptrack::guide_fw {

/// Golden decisions of the boot self-test: {speed_index, ix, iy, heading, action}.
inline constexpr GoldenDecision kGoldenDecisions[] = {
    {0, 16, 7, 47, 2},
    {0, 5, 42, 6, -2},
    {0, 49, 19, 32, 0},
    {1, 16, 47, 42, 2},
    {1, 26, 8, 12, 2},
    {1, 40, 10, 23, 0},
    {2, 55, 34, 54, -2},
    {2, 46, 51, 36, 1},
    {2, 51, 17, 27, 0},
    {3, 32, 36, 1, -2},
    {3, 55, 15, 18, 2},
    {3, 30, 25, 17, 0},
    {4, 47, 8, 16, 2},
    {4, 15, 3, 56, 2},
    {4, 55, 25, 28, 0},
    {5, 14, 29, 3, -2},
    {5, 29, 30, 4, -2},
    {5, 12, 48, 56, 0},
    {6, 33, 18, 51, 2},
    {6, 21, 20, 19, -2},
    {6, 44, 4, 22, 0},
    {7, 37, 36, 56, -2},
    {7, 31, 52, 30, 2},
    {7, 35, 37, 43, 0},
    {8, 15, 6, 6, 2},
    {8, 41, 8, 50, 2},
    {8, 12, 55, 56, 0},
    {9, 6, 47, 31, 2},
    {9, 47, 32, 36, -2},
    {9, 57, 4, 24, 0},
    {10, 46, 23, 40, -2},
    {10, 31, 22, 23, -2},
    {10, 12, 34, 59, 0},
    {11, 21, 55, 48, 0},
    {11, 43, 0, 36, -2},
    {11, 22, 0, 24, -2},
    {12, 41, 54, 17, -2},
    {12, 2, 9, 32, -2},
    {12, 49, 54, 48, 0},
    {13, 54, 27, 29, 2},
    {13, 45, 5, 18, -2},
    {13, 28, 3, 14, 0},
    {14, 9, 34, 7, -2},
    {14, 25, 34, 32, 2},
    {14, 45, 56, 52, 0},
    {15, 15, 24, 62, 2},
    {15, 5, 30, 63, -2},
    {15, 13, 46, 57, 0},
};

}  // namespace mdptrack::guide_fw
