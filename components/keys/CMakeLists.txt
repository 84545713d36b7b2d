# keys: configuration keys declared once (name, type, default, unit, range, doc), no YAML, no DDS.
ddslam_add_library(ddslam_keys SOURCES src/range.cpp PUBLIC_DEPS ddslam_grid)
