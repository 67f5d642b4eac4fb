# HAL: the interfaces the firmware talks to (include/), and the physics model behind them (model/).
add_library(magav_hal INTERFACE)
target_include_directories(magav_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
magav_freestanding(magav_hal)

foreach(part model/noise model cpld)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
