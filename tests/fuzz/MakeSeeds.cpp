// Writes the fuzzers' seed corpora: small valid files of every kind each target reads, so that
// fuzzing starts from inputs that reach deep into the readers. Usage: diaphane_fuzz_seeds DIR
// (creates DIR/dicom, DIR/nrrd, DIR/slices, DIR/headers).

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>
#include <dcmtk/dcmdata/dcrleerg.h>
#include <dcmtk/dcmdata/dcrlerp.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmjpeg/djencode.h>
#include <dcmtk/dcmjpeg/djrplol.h>
#include <dcmtk/dcmjpls/djencode.h>
#include <dcmtk/dcmjpls/djrparam.h>
#include <openjpeg.h>
#include <png.h>
#include <tiffio.h>
#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <jpeglib.h>

namespace {

namespace fs = std::filesystem;

void writeFile(const std::string& path, const void* data, std::size_t size) {
    std::ofstream f(path, std::ios::binary);
    f.write(static_cast<const char*>(data), std::streamsize(size));
}

void writeFile(const std::string& path, const std::string& s) {
    writeFile(path, s.data(), s.size());
}

std::vector<std::uint8_t> gzip(const std::vector<std::uint8_t>& raw) {
    z_stream z{};
    deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
    std::vector<std::uint8_t> out(deflateBound(&z, uLong(raw.size())) + 64);
    z.next_in = const_cast<Bytef*>(raw.data());
    z.avail_in = uInt(raw.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

// ---- DICOM --------------------------------------------------------------------------------

constexpr int kSide = 8;

DcmFileFormat baseImage(int samples, int bits, int frames) {
    DcmFileFormat ff;
    DcmDataset* ds = ff.getDataset();
    char uid[100];
    ds->putAndInsertString(DCM_SOPClassUID,
                           samples == 1 ? UID_CTImageStorage : UID_SecondaryCaptureImageStorage);
    ds->putAndInsertString(DCM_SOPInstanceUID,
                           dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT));
    ds->putAndInsertString(DCM_SeriesInstanceUID, "1.2.3.4");
    ds->putAndInsertString(DCM_StudyInstanceUID, "1.2.3");
    ds->putAndInsertString(DCM_Modality, samples == 1 ? "CT" : "OT");
    ds->putAndInsertString(DCM_SeriesDescription, "seed");
    ds->putAndInsertUint16(DCM_Rows, kSide);
    ds->putAndInsertUint16(DCM_Columns, kSide);
    ds->putAndInsertUint16(DCM_SamplesPerPixel, Uint16(samples));
    ds->putAndInsertString(DCM_PhotometricInterpretation, samples == 1 ? "MONOCHROME2" : "RGB");
    if (samples == 3) ds->putAndInsertUint16(DCM_PlanarConfiguration, 0);
    ds->putAndInsertUint16(DCM_BitsAllocated, Uint16(bits));
    ds->putAndInsertUint16(DCM_BitsStored, Uint16(bits == 16 ? 12 : bits));
    ds->putAndInsertUint16(DCM_HighBit, Uint16(bits == 16 ? 11 : bits - 1));
    ds->putAndInsertUint16(DCM_PixelRepresentation, 0);
    ds->putAndInsertString(DCM_ImagePositionPatient, "-10\\-20\\30");
    ds->putAndInsertString(DCM_ImageOrientationPatient, "1\\0\\0\\0\\1\\0");
    ds->putAndInsertString(DCM_PixelSpacing, "0.5\\0.5");
    ds->putAndInsertString(DCM_SliceThickness, "2");
    if (samples == 1) {
        ds->putAndInsertString(DCM_RescaleIntercept, "-1024");
        ds->putAndInsertString(DCM_RescaleSlope, "1");
        ds->putAndInsertString(DCM_WindowCenter, "40");
        ds->putAndInsertString(DCM_WindowWidth, "400");
    }
    if (frames > 1) {
        ds->putAndInsertString(DCM_NumberOfFrames, std::to_string(frames).c_str());
        std::string offsets;
        for (int f = 0; f < frames; ++f) offsets += (f ? "\\" : "") + std::to_string(2 * f);
        ds->putAndInsertString(DCM_GridFrameOffsetVector, offsets.c_str());
    }
    const std::size_t n = std::size_t(kSide) * kSide * std::size_t(samples) * std::size_t(frames);
    if (bits == 16) {
        std::vector<Uint16> px(n);
        for (std::size_t i = 0; i < n; ++i) px[i] = Uint16((i * 37) % 4096);
        ds->putAndInsertUint16Array(DCM_PixelData, px.data(), unsigned(n));
    } else {
        std::vector<Uint8> px(n);
        for (std::size_t i = 0; i < n; ++i) px[i] = Uint8((i * 13) % 256);
        ds->putAndInsertUint8Array(DCM_PixelData, px.data(), unsigned(n));
    }
    return ff;
}

void saveAs(DcmFileFormat& ff, E_TransferSyntax xfer, const DcmRepresentationParameter* param,
            const std::string& path) {
    DcmDataset* ds = ff.getDataset();
    if (ds->chooseRepresentation(xfer, param).bad() || !ds->canWriteXfer(xfer)) {
        std::fprintf(stderr, "seeds: cannot encode %s\n", path.c_str());
        return;
    }
    if (ff.saveFile(path.c_str(), xfer).bad())
        std::fprintf(stderr, "seeds: cannot write %s\n", path.c_str());
}

struct J2kBuffer {
    std::vector<std::uint8_t> bytes;
    std::size_t pos = 0;
};

OPJ_SIZE_T j2kWrite(void* buf, OPJ_SIZE_T n, void* user) {
    auto* b = static_cast<J2kBuffer*>(user);
    if (b->bytes.size() < b->pos + n) b->bytes.resize(b->pos + n);
    std::memcpy(b->bytes.data() + b->pos, buf, n);
    b->pos += n;
    return n;
}
OPJ_OFF_T j2kSkip(OPJ_OFF_T n, void* user) {
    auto* b = static_cast<J2kBuffer*>(user);
    b->pos += std::size_t(n);
    if (b->bytes.size() < b->pos) b->bytes.resize(b->pos);
    return n;
}
OPJ_BOOL j2kSeek(OPJ_OFF_T n, void* user) {
    static_cast<J2kBuffer*>(user)->pos = std::size_t(n);
    return OPJ_TRUE;
}

// A lossless 8x8 12-bit J2K codestream through OpenJPEG.
std::vector<std::uint8_t> encodeJ2k(const std::vector<Uint16>& px) {
    opj_image_cmptparm_t cp{};
    cp.dx = cp.dy = 1;
    cp.w = cp.h = kSide;
    cp.prec = 12;
    cp.sgnd = 0;
    opj_image_t* img = opj_image_create(1, &cp, OPJ_CLRSPC_GRAY);
    img->x1 = img->y1 = kSide;
    for (std::size_t i = 0; i < px.size(); ++i) img->comps[0].data[i] = px[i];
    opj_cparameters_t p;
    opj_set_default_encoder_parameters(&p);
    p.tcp_numlayers = 1;
    p.tcp_rates[0] = 0;  // lossless
    p.cp_disto_alloc = 1;
    p.numresolution = 2;
    opj_codec_t* c = opj_create_compress(OPJ_CODEC_J2K);
    opj_setup_encoder(c, &p, img);
    J2kBuffer out;
    opj_stream_t* s = opj_stream_create(1 << 16, OPJ_FALSE);
    opj_stream_set_user_data(s, &out, nullptr);
    opj_stream_set_write_function(s, j2kWrite);
    opj_stream_set_skip_function(s, j2kSkip);
    opj_stream_set_seek_function(s, j2kSeek);
    const bool ok = opj_start_compress(c, img, s) && opj_encode(c, s) && opj_end_compress(c, s);
    opj_stream_destroy(s);
    opj_destroy_codec(c);
    opj_image_destroy(img);
    if (!ok) return {};
    if (out.bytes.size() % 2) out.bytes.push_back(0);
    return out.bytes;
}

void writeJ2kDicom(const std::string& path) {
    DcmFileFormat ff = baseImage(1, 16, 1);
    DcmDataset* ds = ff.getDataset();
    std::vector<Uint16> px(kSide * kSide);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = Uint16((i * 37) % 4096);
    const std::vector<std::uint8_t> code = encodeJ2k(px);
    if (code.empty()) return;
    auto* seq = new DcmPixelSequence(DCM_PixelSequenceTag);
    seq->insert(new DcmPixelItem(DCM_PixelItemTag));  // empty basic offset table
    auto* frag = new DcmPixelItem(DCM_PixelItemTag);
    frag->putUint8Array(code.data(), Uint32(code.size()));
    seq->insert(frag);
    auto* pixel = new DcmPixelData(DCM_PixelData);
    pixel->putOriginalRepresentation(EXS_JPEG2000LosslessOnly, nullptr, seq);
    ds->insert(pixel, OFTrue);
    ff.saveFile(path.c_str(), EXS_JPEG2000LosslessOnly);
}

void dicomSeeds(const std::string& dir) {
    DJEncoderRegistration::registerCodecs();
    DJLSEncoderRegistration::registerCodecs();
    DcmRLEEncoderRegistration::registerCodecs();
    {
        DcmFileFormat ff = baseImage(1, 16, 1);
        saveAs(ff, EXS_LittleEndianExplicit, nullptr, dir + "/ct_le.dcm");
    }
    {
        DcmFileFormat ff = baseImage(1, 16, 1);
        saveAs(ff, EXS_LittleEndianImplicit, nullptr, dir + "/ct_implicit.dcm");
    }
    {
        DcmFileFormat ff = baseImage(1, 16, 1);
        saveAs(ff, EXS_BigEndianExplicit, nullptr, dir + "/ct_be.dcm");
    }
    {
        DcmFileFormat ff = baseImage(1, 16, 3);
        saveAs(ff, EXS_LittleEndianExplicit, nullptr, dir + "/ct_multiframe.dcm");
    }
    {
        DcmFileFormat ff = baseImage(1, 16, 1);
        DcmRLERepresentationParameter rle;
        saveAs(ff, EXS_RLELossless, &rle, dir + "/ct_rle.dcm");
    }
    {
        DcmFileFormat ff = baseImage(1, 16, 1);
        DJ_RPLossless lossless;
        saveAs(ff, EXS_JPEGProcess14SV1, &lossless, dir + "/ct_jpeg_lossless.dcm");
    }
    {
        DcmFileFormat ff = baseImage(1, 16, 1);
        DJLSRepresentationParameter jls(2, OFTrue);
        saveAs(ff, EXS_JPEGLSLossless, &jls, dir + "/ct_jpegls.dcm");
    }
    {
        DcmFileFormat ff = baseImage(3, 8, 1);
        saveAs(ff, EXS_LittleEndianExplicit, nullptr, dir + "/rgb_le.dcm");
    }
    {
        DcmFileFormat ff = baseImage(3, 8, 2);
        DcmRLERepresentationParameter rle;
        saveAs(ff, EXS_RLELossless, &rle, dir + "/rgb_rle_2frames.dcm");
    }
    {
        DcmFileFormat ff = baseImage(3, 8, 1);
        DJ_RPLossless lossless;
        saveAs(ff, EXS_JPEGProcess14SV1, &lossless, dir + "/rgb_jpeg.dcm");
    }
    writeJ2kDicom(dir + "/ct_j2k.dcm");
}

// ---- NRRD ---------------------------------------------------------------------------------

void nrrdSeeds(const std::string& dir) {
    std::vector<std::uint8_t> le, be;
    for (int i = 0; i < 4 * 3 * 2; ++i) {
        const std::uint16_t v = std::uint16_t(i * 100);
        le.insert(le.end(), {std::uint8_t(v), std::uint8_t(v >> 8)});
        be.insert(be.end(), {std::uint8_t(v >> 8), std::uint8_t(v)});
    }
    auto attached = [&](const std::string& name, const std::string& header,
                        const std::vector<std::uint8_t>& data) {
        std::vector<std::uint8_t> f(header.begin(), header.end());
        f.insert(f.end(), data.begin(), data.end());
        writeFile(dir + "/" + name, f.data(), f.size());
    };
    const std::string head = "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\n";
    attached("raw_le.nrrd",
             head +
                 "endian: little\nencoding: raw\nspace: left-posterior-superior\n"
                 "space directions: (0.5,0,0) (0,0.5,0) (0,0,2)\nspace origin: (1,2,3)\n\n",
             le);
    attached("raw_be_ras.nrrd",
             head +
                 "endian: big\nencoding: raw\nspace: RAS\n"
                 "space directions: (-1,0,0) (0,1,0) (0,0,1)\n\n",
             be);
    attached("gzip.nrrd", head + "endian: little\nencoding: gzip\nspacings: 1 1 2\n\n", gzip(le));
    std::string ascii = head + "encoding: ascii\n\n";
    for (int i = 0; i < 24; ++i) ascii += std::to_string(i * 3 - 20) + (i % 4 == 3 ? "\n" : " ");
    writeFile(dir + "/ascii.nrrd", ascii);
    std::vector<std::uint8_t> rgb;
    for (int i = 0; i < 12; ++i) rgb.insert(rgb.end(), {std::uint8_t(20 * i), 90, 200});
    attached("rgb.nrrd",
             "NRRD0005\ntype: uchar\ndimension: 4\nsizes: 3 2 2 1\n"
             "kinds: RGB-Color domain domain domain\nencoding: raw\n\n",
             rgb);
    // Detached headers (the fuzz target puts its own bytes in data.raw and data.raw.gz).
    writeFile(dir + "/detached.nhdr",
              "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
              "byte skip: -1\ndata file: data.raw\n");
    writeFile(dir + "/detached_gz.nhdr",
              "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 2\nencoding: gzip\n"
              "line skip: 1\ndata file: data.raw.gz\n");
    writeFile(dir + "/list.nhdr",
              "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
              "data file: LIST\ndata.raw\ndata.raw\n");
    writeFile(dir + "/pattern.nhdr",
              "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 2\nendian: little\n"
              "encoding: raw\ndata file: data.ra%c 1 2 1\n");
}

// ---- slice images -------------------------------------------------------------------------

void pngSeed(const std::string& path, int format, const void* pixels) {
    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    img.width = img.height = kSide;
    img.format = png_uint_32(format);
    png_image_write_to_file(&img, path.c_str(), 0, pixels, 0, nullptr);
}

void sliceSeeds(const std::string& dir) {
    // The first byte is the fuzz target's option byte.
    std::vector<std::uint8_t> rgb(kSide * kSide * 3), grey(kSide * kSide);
    std::vector<std::uint16_t> grey16(kSide * kSide);
    for (int i = 0; i < kSide * kSide; ++i) {
        rgb[3 * std::size_t(i)] = std::uint8_t(i < 32 ? 30 : 200);  // blue gel above, tissue below
        rgb[3 * std::size_t(i) + 1] = std::uint8_t(i < 32 ? 120 : 120);
        rgb[3 * std::size_t(i) + 2] = std::uint8_t(i < 32 ? 220 : 80);
        grey[std::size_t(i)] = std::uint8_t(i * 4);
        grey16[std::size_t(i)] = std::uint16_t(i * 1000);
    }
    const std::string tmp = dir + "/.tmp";
    auto withOptions = [&](const std::string& name, std::uint8_t options) {
        std::ifstream in(tmp, std::ios::binary);
        std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
        bytes.insert(bytes.begin(), char(options));
        writeFile(dir + "/" + name, bytes.data(), bytes.size());
    };
    pngSeed(tmp, PNG_FORMAT_RGB, rgb.data());
    withOptions("rgb_png", 0);
    withOptions("rgb_png_masked_two_slices", 5);
    pngSeed(tmp, PNG_FORMAT_GRAY, grey.data());
    withOptions("grey_png_segmentation", 2);
    pngSeed(tmp, PNG_FORMAT_LINEAR_Y, grey16.data());
    withOptions("grey16_png", 4);
    {
        TIFF* t = TIFFOpen(tmp.c_str(), "w");
        TIFFSetField(t, TIFFTAG_IMAGEWIDTH, kSide);
        TIFFSetField(t, TIFFTAG_IMAGELENGTH, kSide);
        TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 3);
        TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 8);
        TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB);
        TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
        TIFFSetField(t, TIFFTAG_COMPRESSION, COMPRESSION_LZW);
        for (int y = 0; y < kSide; ++y)
            TIFFWriteScanline(t, &rgb[std::size_t(y * kSide * 3)], y, 0);
        TIFFClose(t);
        withOptions("rgb_tiff", 1);
        t = TIFFOpen(tmp.c_str(), "w");
        TIFFSetField(t, TIFFTAG_IMAGEWIDTH, kSide);
        TIFFSetField(t, TIFFTAG_IMAGELENGTH, kSide);
        TIFFSetField(t, TIFFTAG_TILEWIDTH, 16);
        TIFFSetField(t, TIFFTAG_TILELENGTH, 16);
        TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 1);
        TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 8);
        TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISWHITE);
        std::vector<std::uint8_t> tile(16 * 16, 77);
        TIFFWriteTile(t, tile.data(), 0, 0, 0, 0);
        TIFFClose(t);
        withOptions("grey_tiled_tiff", 0);
    }
    {
        jpeg_compress_struct c;
        jpeg_error_mgr err;
        c.err = jpeg_std_error(&err);
        jpeg_create_compress(&c);
        FILE* f = std::fopen(tmp.c_str(), "wb");
        jpeg_stdio_dest(&c, f);
        c.image_width = c.image_height = kSide;
        c.input_components = 3;
        c.in_color_space = JCS_RGB;
        jpeg_set_defaults(&c);
        jpeg_start_compress(&c, TRUE);
        for (int y = 0; y < kSide; ++y) {
            JSAMPROW row = &rgb[std::size_t(y * kSide * 3)];
            jpeg_write_scanlines(&c, &row, 1);
        }
        jpeg_finish_compress(&c);
        jpeg_destroy_compress(&c);
        std::fclose(f);
        withOptions("rgb_jpeg", 1);
    }
    {
        // 24-bit BMP, bottom-up.
        const int stride = kSide * 3;
        std::vector<std::uint8_t> b(54 + std::size_t(stride * kSide), 0);
        auto put32 = [&](std::size_t at, std::uint32_t v) {
            for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = std::uint8_t(v >> (8 * i));
        };
        b[0] = 'B';
        b[1] = 'M';
        put32(2, std::uint32_t(b.size()));
        put32(10, 54);
        put32(14, 40);
        put32(18, kSide);
        put32(22, kSide);
        b[26] = 1;
        b[28] = 24;
        for (int i = 0; i < kSide * kSide; ++i) {
            b[54 + 3 * std::size_t(i)] = rgb[3 * std::size_t(i) + 2];
            b[55 + 3 * std::size_t(i)] = rgb[3 * std::size_t(i) + 1];
            b[56 + 3 * std::size_t(i)] = rgb[3 * std::size_t(i)];
        }
        writeFile(tmp, b.data(), b.size());
        withOptions("rgb_bmp", 0);
    }
    fs::remove(tmp);
}

// ---- NIfTI, MetaImage, MGH ------------------------------------------------------------------

void put(std::vector<std::uint8_t>& b, std::size_t at, const void* v, std::size_t n, bool big) {
    const auto* p = static_cast<const std::uint8_t*>(v);
    for (std::size_t i = 0; i < n; ++i) b[at + i] = big ? p[n - 1 - i] : p[i];
}

void headerSeeds(const std::string& dir) {
    // NIfTI-1, int16 4x3x2 with an sform, single file (vox_offset 352), and gzip'd.
    std::vector<std::uint8_t> nii(352, 0);
    const std::int32_t sizeofHdr = 348;
    put(nii, 0, &sizeofHdr, 4, false);
    const std::int16_t dim[8] = {3, 4, 3, 2, 1, 1, 1, 1};
    for (int i = 0; i < 8; ++i) put(nii, 40 + 2 * std::size_t(i), &dim[i], 2, false);
    const std::int16_t datatype = 4, bitpix = 16, sform = 1;
    put(nii, 70, &datatype, 2, false);
    put(nii, 72, &bitpix, 2, false);
    const float pixdim[4] = {1, 0.5f, 0.5f, 2};
    for (int i = 0; i < 4; ++i) put(nii, 76 + 4 * std::size_t(i), &pixdim[i], 4, false);
    const float offset = 352, slope = 1;
    put(nii, 108, &offset, 4, false);
    put(nii, 112, &slope, 4, false);
    put(nii, 254, &sform, 2, false);
    const float srow[12] = {-0.5f, 0, 0, 10, 0, -0.5f, 0, 20, 0, 0, 2, -30};
    for (int i = 0; i < 12; ++i) put(nii, 280 + 4 * std::size_t(i), &srow[i], 4, false);
    std::memcpy(nii.data() + 344, "n+1\0", 4);
    for (int i = 0; i < 24; ++i) nii.insert(nii.end(), {std::uint8_t(i * 9), 0});
    writeFile(dir + "/int16.nii", nii.data(), nii.size());
    const auto niiGz = gzip(nii);
    writeFile(dir + "/int16.nii.gz", niiGz.data(), niiGz.size());

    // MetaImage with the data after the header, and one naming data.raw.
    std::string mha =
        "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 0.5 0.5 2\n"
        "Offset = 1 2 3\nTransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_USHORT\n"
        "ElementByteOrderMSB = False\nElementDataFile = LOCAL\n";
    for (int i = 0; i < 24; ++i) mha += std::string{char(i * 7), 1};
    writeFile(dir + "/local.mha", mha);
    writeFile(dir + "/detached.mha",
              "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
              "CompressedData = False\nElementDataFile = data.raw\n");

    // MGH: float 3x2x2, with RAS, two frames; and the same gzip'd as .mgz would be.
    std::vector<std::uint8_t> mgh(284, 0);
    const std::int32_t ints[6] = {1, 3, 2, 2, 2, 3};
    for (int i = 0; i < 6; ++i) put(mgh, 4 * std::size_t(i), &ints[i], 4, true);
    const std::int16_t goodRas = 1;
    put(mgh, 28, &goodRas, 2, true);
    const float ras[15] = {1, 1, 2, -1, 0, 0, 0, 0, -1, 0, 1, 0, 5, -6, 7};
    for (int i = 0; i < 15; ++i) put(mgh, 30 + 4 * std::size_t(i), &ras[i], 4, true);
    for (int i = 0; i < 24; ++i) {
        const float v = float(i) * 1.5f;
        mgh.resize(mgh.size() + 4);
        put(mgh, mgh.size() - 4, &v, 4, true);
    }
    writeFile(dir + "/float.mgh", mgh.data(), mgh.size());
    const auto mgz = gzip(mgh);
    writeFile(dir + "/float.mgz", mgz.data(), mgz.size());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
        return 2;
    }
    const std::string root = argv[1];
    for (const char* sub : {"dicom", "nrrd", "slices", "headers"})
        fs::create_directories(root + "/" + sub);
    dicomSeeds(root + "/dicom");
    nrrdSeeds(root + "/nrrd");
    sliceSeeds(root + "/slices");
    headerSeeds(root + "/headers");
    std::size_t n = 0;
    for (const auto& e : fs::recursive_directory_iterator(root)) n += e.is_regular_file();
    std::printf("wrote %zu seed files to %s\n", n, root.c_str());
    return 0;
}
