# Sources of the motor layer: the pool and its territories, Fuglevand recruitment, firing
# files of opendihu/OpenCMISS, innervation zones, and their assembly into stimulation events.
target_sources(muscle_emg_core PRIVATE
  firing_table_import.cpp
  fuglevand_recruitment.cpp
  innervation_zone.cpp
  motor_unit_pool.cpp
  motor_unit_stimulation.cpp
  motor_units.cpp)
