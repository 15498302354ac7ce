add_subdirectory(golog)
add_subdirectory(planner)
