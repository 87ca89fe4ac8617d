#pragma once
// Canary: a host tool header.
