seastrip_module(wave SOURCES dispersion.cpp DEPENDS seastrip_core)
