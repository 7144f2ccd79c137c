# Host plant simulator. link/: firmware links (host, PIL) used by the runner.
add_subdirectory(link)
