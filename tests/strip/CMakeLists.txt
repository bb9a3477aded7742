seastrip_test(test_strip SOURCES test_box_barge.cpp test_forward_speed.cpp test_asymmetric.cpp LINK seastrip_motion seastrip_barge)
seastrip_test(test_options SOURCES test_options.cpp LINK seastrip_strip)
