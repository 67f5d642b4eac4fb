# cmake -DELF=image.elf -DSIZE=<size> -DNM=<nm> -DFLASH_BUDGET=n -DRAM_BUDGET=n -DREPORT=out.txt -P check_image.cmake
# The post-build check of a firmware image: flash = text + data (the .data initialisers live in flash),
# RAM = data + bss (the stack is a reserved section, counted in bss). Fails over budget, and if the image
# defines or refers to the heap (malloc and friends, _sbrk), C++ allocation, exceptions or RTTI.
execute_process(COMMAND ${SIZE} -B -d ${ELF} OUTPUT_VARIABLE size_out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SIZE} failed on ${ELF}")
endif()
string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" row "${size_out}")
set(text ${CMAKE_MATCH_1})
set(data ${CMAKE_MATCH_2})
set(bss ${CMAKE_MATCH_3})
math(EXPR flash "${text} + ${data}")
math(EXPR ram "${data} + ${bss}")
get_filename_component(image ${ELF} NAME_WE)
set(report "${image}: flash ${flash} B of budget ${FLASH_BUDGET} B; RAM ${ram} B (data ${data} + bss and stack ${bss}) of budget ${RAM_BUDGET} B\n")
file(WRITE ${REPORT} "${report}${size_out}")
message(STATUS "${report}")
if(flash GREATER FLASH_BUDGET)
  message(FATAL_ERROR "${image} is over its flash budget: ${flash} > ${FLASH_BUDGET} bytes")
endif()
if(ram GREATER RAM_BUDGET)
  message(FATAL_ERROR "${image} is over its RAM budget: ${ram} > ${RAM_BUDGET} bytes")
endif()

execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${ELF}")
endif()
set(forbidden malloc _malloc_r calloc _calloc_r realloc _realloc_r free _free_r _sbrk _sbrk_r
    _Znwj _Znaj _ZdlPv _ZdaPv __cxa_throw __cxa_allocate_exception __gxx_personality_v0 __dynamic_cast
    __cxa_guard_acquire __cxa_atexit atexit __aeabi_atexit)
foreach(name IN LISTS forbidden)
  if(symbols MATCHES "(^|\n)[0-9a-fA-F ]* [A-Za-z] ${name}(\n|$)")
    message(FATAL_ERROR "${image} links ${name}: the firmware images must not use the heap, exceptions or RTTI")
  endif()
endforeach()
