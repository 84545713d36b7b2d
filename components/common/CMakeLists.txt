# common: logging, configuration loading and validation, the process skeleton.
ddslam_add_library(ddslam_log SOURCES src/log.cpp PUBLIC_DEPS Threads::Threads)
