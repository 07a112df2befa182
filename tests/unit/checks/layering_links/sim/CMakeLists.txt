add_library(sim_plant INTERFACE)
