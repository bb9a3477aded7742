seastrip_module(core SOURCES error.cpp DEPENDS Eigen3::Eigen Boost::headers fmt::fmt Threads::Threads)
