seastrip_test(test_motion SOURCES test_motions.cpp test_response.cpp LINK seastrip_motion)
