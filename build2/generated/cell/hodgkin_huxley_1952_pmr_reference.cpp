#define MUSCLE_EMG_CELL_PART_REFERENCE
#include "hodgkin_huxley_1952_pmr.inc"
