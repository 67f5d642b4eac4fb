# The STM32F411 OTG FS (Synopsys DWC2) device driver, over a register block passed by reference.
add_library(magav_usb_dwc2 STATIC src/dwc2_controller.cpp)
target_include_directories(magav_usb_dwc2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(magav_usb_dwc2 PUBLIC magav_usb_device)
magav_freestanding(magav_usb_dwc2)
magav_set_warnings(magav_usb_dwc2)
