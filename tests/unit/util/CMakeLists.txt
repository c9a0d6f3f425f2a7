muscle_emg_unit_test(test_units test_units.cpp)
