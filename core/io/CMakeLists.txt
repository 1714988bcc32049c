# diaphane_io: every file reader behind io::loadVolume. DCMTK, OpenJPEG, libjpeg, libtiff and
# zlib are used only in src/ and never appear in include/io/: the rest of the program sees a
# diaphane::Volume.
find_package(DCMTK REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENJPEG REQUIRED IMPORTED_TARGET libopenjp2)
find_package(JPEG REQUIRED)
find_package(TIFF REQUIRED)
find_package(ZLIB REQUIRED)
# The brick store: Debian's serial HDF5 (hdf5.pc points at the MPI build, so name the serial
# one) and expat for BigDataViewer's XML.
pkg_check_modules(HDF5_SERIAL REQUIRED IMPORTED_TARGET GLOBAL hdf5-serial)
find_package(EXPAT REQUIRED)

add_library(diaphane_io STATIC
    src/BackgroundMask.cpp
    src/BrickCodec.cpp
    src/BrickStore.cpp
    src/StoreBrickSource.cpp
    src/ByteSource.cpp
    src/DicomFile.cpp
    src/DicomFragments.cpp
    src/DicomLoader.cpp
    src/DicomPixels.cpp
    src/DicomRle.cpp
    src/DicomSeries.cpp
    src/DicomText.cpp
    src/FileUtil.cpp
    src/Hdf5.cpp
    src/ImageDecoder.cpp
    src/Jpeg2000.cpp
    src/LabelTable.cpp
    src/LabelMapDetection.cpp
    src/LabelVolume.cpp
    src/MetaImageReader.cpp
    src/NiftiReader.cpp
    src/MghReader.cpp
    src/NrrdReader.cpp
    src/PayloadFiles.cpp
    src/Progress.cpp
    src/PyramidBuilder.cpp
    src/RawPayload.cpp
    src/RawReader.cpp
    src/SceneBuilder.cpp
    src/SliceSpacing.cpp
    src/SliceStack.cpp
    src/StoreConversion.cpp
    src/StoreLayout.cpp
    src/StoreLoader.cpp
    src/StoreSidecars.cpp
    src/StoreWriter.cpp
    src/Utf8Text.cpp
    src/VolumeAssembler.cpp
    src/VolumeLoader.cpp
    src/XmlTree.cpp
)
target_include_directories(diaphane_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(diaphane_io
    PUBLIC diaphane_core
    PRIVATE DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::oflog DCMTK::ofstd
            PkgConfig::OPENJPEG JPEG::JPEG TIFF::TIFF ZLIB::ZLIB PNG::PNG Threads::Threads
            PkgConfig::HDF5_SERIAL EXPAT::EXPAT
            diaphane_warnings
)

# White-box tests and fuzz targets also reach the internal headers; nothing else should.
add_library(diaphane_io_internal INTERFACE)
target_include_directories(diaphane_io_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(diaphane_io_internal INTERFACE diaphane_io PkgConfig::HDF5_SERIAL)
