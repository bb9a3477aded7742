seastrip_module(drift SOURCES scattering.cpp mean_drift.cpp sea.cpp DEPENDS seastrip_motion)
