# silo_pipeline: the bounded channel between the simulation thread and its consumers, and the SIGINT/SIGTERM stop flag. Header-only channel; signals.cpp is the only source.
add_library(silo_pipeline STATIC signals.cpp)
target_include_directories(silo_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)  # the project root
target_link_libraries(silo_pipeline PUBLIC Threads::Threads)
