// Stand-in for the firmware platform header (the canary tree's upper layer).
#pragma once
