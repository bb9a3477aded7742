seastrip_module(barge SOURCES oscillator.cpp added_mass.cpp barge.cpp DEPENDS seastrip_wave)
