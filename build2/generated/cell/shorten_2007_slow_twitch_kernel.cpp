#define MUSCLE_EMG_CELL_PART_KERNEL
#include "shorten_2007_slow_twitch.inc"
