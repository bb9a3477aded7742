seastrip_test(test_layers SOURCES test_layers.cpp)
