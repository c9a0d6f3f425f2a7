#define MUSCLE_EMG_CELL_PART_KERNEL
#include "shorten_2007.inc"
