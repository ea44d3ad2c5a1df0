# libisph_sim: the ISPH solver. No GL, no PNG, no CLI.
file(GLOB ISPH_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp)
add_library(isph_sim STATIC ${ISPH_SIM_SOURCES})
target_include_directories(isph_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(isph_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
target_compile_definitions(isph_sim PUBLIC ISPH_VERSION="${PROJECT_VERSION}")
