#pragma once
// Canary: a firmware header.
