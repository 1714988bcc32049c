# libFuzzer targets for the DICOM, NRRD, slice-stack and other header (NIfTI, MetaImage, MGH)
# entry points, and the seed corpus
# generator. Configure a separate build with clang and coverage instrumentation, e.g.
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDIAPHANE_FUZZ=ON \
#         -DCMAKE_C_FLAGS=-fsanitize=fuzzer-no-link,address,undefined \
#         -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined
# (scripts/test.sh does this and runs each target for a bounded time).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DIAPHANE_FUZZ needs clang (libFuzzer); set CMAKE_CXX_COMPILER=clang++")
endif()
find_package(DCMTK REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENJPEG REQUIRED IMPORTED_TARGET libopenjp2)
find_package(TIFF REQUIRED)
find_package(JPEG REQUIRED)
find_package(ZLIB REQUIRED)

foreach(target dicom nrrd slices headers)
    if(target STREQUAL "dicom")
        set(source FuzzDicom.cpp)
    elseif(target STREQUAL "nrrd")
        set(source FuzzNrrd.cpp)
    elseif(target STREQUAL "headers")
        set(source FuzzHeaders.cpp)
    else()
        set(source FuzzSliceStack.cpp)
    endif()
    add_executable(fuzz_${target} ${source})
    target_link_libraries(fuzz_${target} PRIVATE diaphane_io diaphane_warnings)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(diaphane_fuzz_seeds MakeSeeds.cpp)
target_link_libraries(diaphane_fuzz_seeds PRIVATE DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls
                      PkgConfig::OPENJPEG PNG::PNG TIFF::TIFF JPEG::JPEG ZLIB::ZLIB)
