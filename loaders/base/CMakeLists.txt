md3r_add_module(md3r_base SOURCES error.cpp math.cpp DEPS glm::glm)
