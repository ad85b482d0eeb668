# gvdx_ompl: OMPL's Informed RRT* on gvdx maps, shared by `gvdx plan` and `gvdx bench` (the paper's
# Fig. 6 baseline). Its own layer so that OMPL stays out of gvdx::core. OMPL (Debian libompl-dev)
# is optional: without it the library still builds and haveOmpl() says false.
target_sources(gvdx_ompl PRIVATE informed_rrt.cpp)
find_package(ompl QUIET)
if(OMPL_FOUND)
  target_include_directories(gvdx_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # OMPL's config gives plain variables (absolute paths of libompl.so and Boost's .so files, no
  # target). Here they are linked through gvdx_ompl_libraries; an installed gvdx::ompl links
  # gvdx::ompl_libraries instead, the target gvdxConfig.cmake makes from the consumer's own
  # find_package(ompl), so that no path of this machine is written into the export (cmake/install.cmake
  # tells the config whether to, by whether gvdx_ompl_libraries exists).
  add_library(gvdx_ompl_libraries INTERFACE)
  target_link_libraries(gvdx_ompl_libraries INTERFACE ${OMPL_LIBRARIES})
  target_link_libraries(gvdx_ompl PRIVATE $<BUILD_INTERFACE:gvdx_ompl_libraries>
                                          $<INSTALL_INTERFACE:gvdx::ompl_libraries>)
  target_compile_definitions(gvdx_ompl PRIVATE GVDX_HAVE_OMPL=1)
endif()
