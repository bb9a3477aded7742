seastrip_module(motion SOURCES motions.cpp seakeeping.cpp response.cpp DEPENDS seastrip_strip)
