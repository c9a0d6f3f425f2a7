#define MUSCLE_EMG_CELL_PART_KERNEL
#include "hodgkin_huxley_1952_pmr.inc"
