add_subdirectory(golog)
add_subdirectory(planner)
add_subdirectory(monitor)
