seastrip_module(motion SOURCES motions.cpp seakeeping.cpp DEPENDS seastrip_strip)
