#define MUSCLE_EMG_CELL_PART_REFERENCE
#include "shorten_2007.inc"
