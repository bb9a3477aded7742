# Close-fit (Frank) and its special functions.
seastrip_test(test_exponential_integral SOURCES test_exponential_integral.cpp LINK seastrip_section)
