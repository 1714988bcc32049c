#include "ImageDecoder.h"

#include <png.h>
#include <tiffio.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>

#include "core/Error.h"

namespace diaphane::io {
namespace {

constexpr int kMaxSide = 1 << 16;

void checkSize(long w, long h, std::size_t maxPixels, const std::string& subject) {
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide) {
        throw Error(subject, "image size " + std::to_string(w) + "x" + std::to_string(h) +
                                 " is out of range");
    }
    if (std::size_t(w) * std::size_t(h) > maxPixels) {
        throw Error(subject, "image of " + std::to_string(w) + "x" + std::to_string(h) +
                                 " pixels is larger than the memory budget allows");
    }
}

// A compressed image cannot hold more than so many pixels per byte of its file: Huffman-coded
// JPEG spends at least one bit on each 8x8 block's DC term (512 pixels a byte), deflate
// expands at most 1032-fold and PNG's densest rows pack 8 pixels a byte. A header that
// declares more is corrupt; refusing it before the pixel buffer is allocated keeps a few
// hundred bytes from costing gigabytes (found by fuzz_slices).
constexpr std::size_t kMaxJpegPixelsPerByte = 1024;
constexpr std::size_t kMaxPngPixelsPerByte = 16384;

void checkPlausible(long w, long h, std::size_t fileBytes, std::size_t maxPerByte,
                    const char* format, const std::string& subject) {
    if (std::size_t(w) * std::size_t(h) / maxPerByte > fileBytes) {
        throw Error(subject, std::string("corrupt ") + format + ": the header declares " +
                                 std::to_string(w) + "x" + std::to_string(h) +
                                 " pixels, more than " + std::to_string(fileBytes) +
                                 " bytes can hold");
    }
}

// ---- PNG ---------------------------------------------------------------------------------

struct PngSource {
    const std::uint8_t* data;
    std::size_t size;
    std::size_t pos;
    std::string error;
};

void pngRead(png_structp png, png_bytep out, png_size_t n) {
    auto* s = static_cast<PngSource*>(png_get_io_ptr(png));
    if (n > s->size - s->pos) png_error(png, "file ends early");
    std::memcpy(out, s->data + s->pos, n);
    s->pos += n;
}

void pngFail(png_structp png, png_const_charp msg) {
    auto* s = static_cast<PngSource*>(png_get_error_ptr(png));
    s->error = msg ? msg : "error";
    png_longjmp(png, 1);
}

void pngWarn(png_structp, png_const_charp) {}

class PngReader {
public:
    PngReader(const std::uint8_t* data, std::size_t size) : src_{data, size, 0, {}} {
        png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &src_, pngFail, pngWarn);
        if (png_) info_ = png_create_info_struct(png_);
    }
    ~PngReader() { png_destroy_read_struct(&png_, &info_, nullptr); }
    PngReader(const PngReader&) = delete;
    PngReader& operator=(const PngReader&) = delete;

    // Only plain data lives in the functions that call setjmp, so longjmp skips no destructor.
    bool readHeader(ImageInfo& info) {
        if (!png_ || !info_) return false;
        if (setjmp(png_jmpbuf(png_))) return false;
        png_set_read_fn(png_, &src_, pngRead);
        png_set_user_limits(png_, kMaxSide, kMaxSide);
        png_read_info(png_, info_);
        const int colorType = png_get_color_type(png_, info_);
        const int depth = png_get_bit_depth(png_, info_);
        if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png_);
        if (colorType == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png_);
        if (colorType & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png_);
        if (depth == 16) png_set_swap(png_);  // PNG is big endian; the host is not
        png_set_interlace_handling(png_);
        png_read_update_info(png_, info_);
        info.width = int(png_get_image_width(png_, info_));
        info.height = int(png_get_image_height(png_, info_));
        info.channels = int(png_get_channels(png_, info_));
        info.bitDepth = int(png_get_bit_depth(png_, info_));
        rowBytes_ = png_get_rowbytes(png_, info_);
        return true;
    }
    bool readRows(png_bytep* rows) {
        if (setjmp(png_jmpbuf(png_))) return false;
        png_read_image(png_, rows);
        return true;
    }
    std::size_t rowBytes() const { return rowBytes_; }
    const std::string& error() const { return src_.error; }

private:
    PngSource src_;
    png_structp png_ = nullptr;
    png_infop info_ = nullptr;
    std::size_t rowBytes_ = 0;
};

DecodedImage decodePng(const std::uint8_t* data, std::size_t size, const std::string& subject,
                       std::size_t maxPixels, bool headerOnly) {
    PngReader r(data, size);
    ImageInfo info;
    if (!r.readHeader(info)) throw Error(subject, "corrupt PNG: " + r.error());
    DecodedImage img;
    img.width = info.width;
    img.height = info.height;
    img.channels = info.channels;
    img.bitDepth = info.bitDepth;
    if (headerOnly) return img;
    checkSize(info.width, info.height, maxPixels, subject);
    checkPlausible(info.width, info.height, size, kMaxPngPixelsPerByte, "PNG", subject);
    if ((info.channels != 1 && info.channels != 3) || (info.bitDepth != 8 && info.bitDepth != 16)) {
        throw Error(subject, "PNG with " + std::to_string(info.channels) + " channels of " +
                                 std::to_string(info.bitDepth) + " bits is not supported");
    }
    const std::size_t expected = std::size_t(info.width) * info.channels * (info.bitDepth / 8);
    if (r.rowBytes() != expected) throw Error(subject, "unexpected PNG row size");
    img.pixels.resize(expected * std::size_t(info.height));
    std::vector<png_bytep> rows(static_cast<std::size_t>(info.height));
    for (int y = 0; y < info.height; ++y)
        rows[std::size_t(y)] = img.pixels.data() + std::size_t(y) * expected;
    if (!r.readRows(rows.data())) throw Error(subject, "corrupt PNG: " + r.error());
    return img;
}

// ---- JPEG --------------------------------------------------------------------------------

struct JpegError {
    jpeg_error_mgr mgr;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

void jpegFail(j_common_ptr c) {
    auto* e = reinterpret_cast<JpegError*>(c->err);
    c->err->format_message(c, e->message);
    std::longjmp(e->jump, 1);
}

void jpegQuiet(j_common_ptr, int) {}

class JpegReader {
public:
    JpegReader(const std::uint8_t* data, std::size_t size) {
        std::memset(&err_, 0, sizeof err_);
        cinfo_.err = jpeg_std_error(&err_.mgr);
        err_.mgr.error_exit = jpegFail;
        err_.mgr.emit_message = jpegQuiet;
        data_ = data;
        size_ = size;
    }
    ~JpegReader() {
        if (created_) jpeg_destroy_decompress(&cinfo_);
    }
    JpegReader(const JpegReader&) = delete;
    JpegReader& operator=(const JpegReader&) = delete;

    bool readHeader(ImageInfo& info) {
        if (setjmp(err_.jump)) return false;
        jpeg_create_decompress(&cinfo_);
        created_ = true;
        jpeg_mem_src(&cinfo_, data_, static_cast<unsigned long>(size_));
        jpeg_read_header(&cinfo_, TRUE);
        if (cinfo_.data_precision != 8) {
            std::snprintf(err_.message, sizeof err_.message, "%d-bit JPEG is not supported",
                          cinfo_.data_precision);
            return false;
        }
        if (cinfo_.jpeg_color_space == JCS_CMYK || cinfo_.jpeg_color_space == JCS_YCCK) {
            std::snprintf(err_.message, sizeof err_.message, "CMYK JPEG is not supported");
            return false;
        }
        cinfo_.out_color_space = cinfo_.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
        info.width = int(cinfo_.image_width);
        info.height = int(cinfo_.image_height);
        info.channels = cinfo_.num_components == 1 ? 1 : 3;
        info.bitDepth = 8;
        return true;
    }
    bool readRows(std::uint8_t* out, std::size_t rowBytes) {
        if (setjmp(err_.jump)) return false;
        jpeg_start_decompress(&cinfo_);
        if (cinfo_.output_components * std::size_t(cinfo_.output_width) != rowBytes) {
            std::snprintf(err_.message, sizeof err_.message, "unexpected JPEG output size");
            return false;
        }
        while (cinfo_.output_scanline < cinfo_.output_height) {
            JSAMPROW row = out + std::size_t(cinfo_.output_scanline) * rowBytes;
            if (jpeg_read_scanlines(&cinfo_, &row, 1) != 1) {
                std::snprintf(err_.message, sizeof err_.message, "JPEG data ends early");
                return false;
            }
        }
        jpeg_finish_decompress(&cinfo_);
        return true;
    }
    const char* error() const { return err_.message; }

private:
    jpeg_decompress_struct cinfo_{};
    JpegError err_;
    const std::uint8_t* data_;
    std::size_t size_;
    bool created_ = false;
};

DecodedImage decodeJpeg(const std::uint8_t* data, std::size_t size, const std::string& subject,
                        std::size_t maxPixels, bool headerOnly) {
    JpegReader r(data, size);
    ImageInfo info;
    if (!r.readHeader(info)) throw Error(subject, std::string("corrupt JPEG: ") + r.error());
    DecodedImage img;
    img.width = info.width;
    img.height = info.height;
    img.channels = info.channels;
    img.bitDepth = 8;
    if (headerOnly) return img;
    checkSize(info.width, info.height, maxPixels, subject);
    checkPlausible(info.width, info.height, size, kMaxJpegPixelsPerByte, "JPEG", subject);
    const std::size_t rowBytes = std::size_t(info.width) * std::size_t(info.channels);
    img.pixels.resize(rowBytes * std::size_t(info.height));
    if (!r.readRows(img.pixels.data(), rowBytes)) {
        throw Error(subject, std::string("corrupt JPEG: ") + r.error());
    }
    return img;
}

// ---- TIFF --------------------------------------------------------------------------------

struct TiffSource {
    const std::uint8_t* data;
    std::size_t size;
    std::size_t pos;
    std::string error;
};

tmsize_t tiffRead(thandle_t h, void* buf, tmsize_t n) {
    auto* s = static_cast<TiffSource*>(h);
    if (n < 0) return 0;
    const std::size_t k =
        std::min<std::size_t>(std::size_t(n), s->size - std::min(s->pos, s->size));
    std::memcpy(buf, s->data + s->pos, k);
    s->pos += k;
    return tmsize_t(k);
}
tmsize_t tiffWrite(thandle_t, void*, tmsize_t) { return 0; }
toff_t tiffSeek(thandle_t h, toff_t off, int whence) {
    auto* s = static_cast<TiffSource*>(h);
    std::uint64_t base = whence == SEEK_CUR ? s->pos : whence == SEEK_END ? s->size : 0;
    const std::uint64_t target = base + off;
    if (target > s->size) return toff_t(-1);
    s->pos = std::size_t(target);
    return target;
}
int tiffClose(thandle_t) { return 0; }
toff_t tiffSize(thandle_t h) { return static_cast<TiffSource*>(h)->size; }
int tiffMap(thandle_t, void**, toff_t*) { return 0; }
void tiffUnmap(thandle_t, void*, toff_t) {}

int tiffError(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
    auto* s = static_cast<TiffSource*>(user);
    if (s->error.empty()) {
        char buf[512];
        std::vsnprintf(buf, sizeof buf, fmt, ap);
        s->error = (module ? std::string(module) + ": " : std::string()) + buf;
    }
    return 1;
}
int tiffWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

struct TiffCloser {
    void operator()(TIFF* t) const { TIFFClose(t); }
};
struct TiffOptionsFree {
    void operator()(TIFFOpenOptions* o) const { TIFFOpenOptionsFree(o); }
};

DecodedImage decodeTiff(const std::uint8_t* data, std::size_t size, const std::string& subject,
                        std::size_t maxPixels, bool headerOnly) {
    TiffSource src{data, size, 0, {}};
    std::unique_ptr<TIFFOpenOptions, TiffOptionsFree> opts(TIFFOpenOptionsAlloc());
    TIFFOpenOptionsSetErrorHandlerExtR(opts.get(), tiffError, &src);
    TIFFOpenOptionsSetWarningHandlerExtR(opts.get(), tiffWarning, &src);
    TIFFOpenOptionsSetMaxSingleMemAlloc(
        opts.get(),
        tmsize_t(std::min<std::size_t>(maxPixels * 8 + (1 << 20), std::size_t(1) << 31)));
    std::unique_ptr<TIFF, TiffCloser> tif(
        TIFFClientOpenExt(subject.c_str(), "rm", &src, tiffRead, tiffWrite, tiffSeek, tiffClose,
                          tiffSize, tiffMap, tiffUnmap, opts.get()));
    auto fail = [&](const std::string& what) {
        throw Error(subject, "corrupt TIFF: " + (src.error.empty() ? what : src.error));
    };
    if (!tif) fail("cannot open");
    std::uint32_t w = 0, h = 0;
    std::uint16_t spp = 1, bps = 1, photometric = PHOTOMETRIC_MINISBLACK,
                  planar = PLANARCONFIG_CONTIG;
    if (!TIFFGetField(tif.get(), TIFFTAG_IMAGEWIDTH, &w) ||
        !TIFFGetField(tif.get(), TIFFTAG_IMAGELENGTH, &h))
        fail("no image size");
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLESPERPIXEL, &spp);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_BITSPERSAMPLE, &bps);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_PLANARCONFIG, &planar);
    if (!TIFFGetField(tif.get(), TIFFTAG_PHOTOMETRIC, &photometric))
        photometric = spp >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK;
    const bool grey =
        (photometric == PHOTOMETRIC_MINISBLACK || photometric == PHOTOMETRIC_MINISWHITE) &&
        (spp == 1 || spp == 2);
    const bool rgb = photometric == PHOTOMETRIC_RGB && (spp == 3 || spp == 4);
    const bool direct = (grey || rgb) && (bps == 8 || bps == 16) && planar == PLANARCONFIG_CONTIG &&
                        !TIFFIsTiled(tif.get());
    DecodedImage img;
    img.width = int(w);
    img.height = int(h);
    img.channels = grey ? 1 : 3;
    img.bitDepth = direct ? bps : 8;
    if (headerOnly) return img;
    checkSize(long(w), long(h), maxPixels, subject);
    const std::size_t outRow =
        std::size_t(w) * std::size_t(img.channels) * std::size_t(img.bitDepth / 8);
    img.pixels.resize(outRow * h);
    if (direct) {
        const tmsize_t scan = TIFFScanlineSize(tif.get());
        const std::size_t inRow = std::size_t(w) * spp * (bps / 8);
        if (scan <= 0 || std::size_t(scan) < inRow) fail("bad scanline size");
        std::vector<std::uint8_t> line(static_cast<std::size_t>(scan));
        for (std::uint32_t y = 0; y < h; ++y) {
            if (TIFFReadScanline(tif.get(), line.data(), y, 0) < 0)
                fail("cannot read row " + std::to_string(y));
            std::uint8_t* out = img.pixels.data() + std::size_t(y) * outRow;
            const std::size_t bytes = bps / 8;
            for (std::uint32_t x = 0; x < w; ++x)
                for (int c = 0; c < img.channels; ++c)
                    std::memcpy(out + (std::size_t(x) * img.channels + c) * bytes,
                                line.data() + (std::size_t(x) * spp + c) * bytes, bytes);
            if (photometric == PHOTOMETRIC_MINISWHITE) {
                for (std::size_t i = 0; i < outRow; i += bytes) {
                    if (bytes == 1)
                        out[i] = std::uint8_t(255 - out[i]);
                    else {
                        std::uint16_t v;
                        std::memcpy(&v, out + i, 2);
                        v = std::uint16_t(65535 - v);
                        std::memcpy(out + i, &v, 2);
                    }
                }
            }
        }
        return img;
    }
    // Everything else (palette, tiles, planar, 1-bit, YCbCr, ...) through libtiff's RGBA path.
    std::vector<std::uint32_t> raster(std::size_t(w) * h);
    if (!TIFFReadRGBAImageOriented(tif.get(), w, h, raster.data(), ORIENTATION_TOPLEFT, 0))
        fail("cannot decode the image");
    for (std::size_t i = 0; i < raster.size(); ++i) {
        const std::uint32_t p = raster[i];
        if (img.channels == 1) {
            img.pixels[i] = std::uint8_t(TIFFGetR(p));
        } else {
            img.pixels[i * 3 + 0] = std::uint8_t(TIFFGetR(p));
            img.pixels[i * 3 + 1] = std::uint8_t(TIFFGetG(p));
            img.pixels[i * 3 + 2] = std::uint8_t(TIFFGetB(p));
        }
    }
    return img;
}

// ---- BMP ---------------------------------------------------------------------------------

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}
std::uint16_t le16(const std::uint8_t* p) { return std::uint16_t(p[0] | p[1] << 8); }

// Position and width of a channel mask, for BI_BITFIELDS.
void maskShift(std::uint32_t mask, int& shift, int& bits) {
    shift = 0;
    bits = 0;
    if (!mask) return;
    while (!(mask & 1u)) mask >>= 1, ++shift;
    while (mask & 1u) mask >>= 1, ++bits;
}

DecodedImage decodeBmp(const std::uint8_t* d, std::size_t size, const std::string& subject,
                       std::size_t maxPixels, bool headerOnly) {
    auto fail = [&](const std::string& why) -> DecodedImage {
        throw Error(subject, "corrupt BMP: " + why);
    };
    if (size < 26 || d[0] != 'B' || d[1] != 'M') return fail("no BM header");
    const std::uint32_t dataOffset = le32(d + 10);
    const std::uint32_t dib = le32(d + 14);
    long w, h;
    int bpp;
    std::uint32_t compression = 0, colorsUsed = 0;
    int paletteEntry = 4;
    if (dib == 12) {
        w = le16(d + 18);
        h = std::int16_t(le16(d + 20));
        bpp = le16(d + 24);
        paletteEntry = 3;
    } else if (dib >= 40 && dib <= 124) {
        if (size < 14 + 40) return fail("header is cut off");
        w = std::int32_t(le32(d + 18));
        h = std::int32_t(le32(d + 22));
        bpp = le16(d + 28);
        compression = le32(d + 30);
        colorsUsed = le32(d + 46);
    } else {
        return fail("unknown header size " + std::to_string(dib));
    }
    const bool topDown = h < 0;
    if (h == std::numeric_limits<std::int32_t>::min()) return fail("bad height");
    h = topDown ? -h : h;
    std::uint32_t masks[3] = {0x00FF0000u, 0x0000FF00u, 0x000000FFu};
    if (bpp == 16) masks[0] = 0x7C00u, masks[1] = 0x03E0u, masks[2] = 0x001Fu;
    if (compression == 3 || compression == 6) {
        if (bpp != 16 && bpp != 32) return fail("bit fields need 16 or 32 bits per pixel");
        if (14 + std::size_t(dib) + (dib == 40 ? 12 : 0) > size || 14 + 40 + 12 > size)
            return fail("masks are cut off");
        for (int c = 0; c < 3; ++c) masks[c] = le32(d + 14 + 40 + 4 * c);
    } else if (compression != 0) {
        return fail("compression " + std::to_string(compression) +
                    " (RLE, JPEG or PNG in BMP) is not supported");
    }
    if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24 && bpp != 32) {
        return fail(std::to_string(bpp) + " bits per pixel");
    }
    // Palette.
    std::vector<std::uint8_t> palette;  // RGB triples
    bool greyPalette = true;
    if (bpp <= 8) {
        const std::size_t count = colorsUsed ? colorsUsed : (std::size_t(1) << bpp);
        if (count > 256) return fail("palette has " + std::to_string(count) + " entries");
        std::size_t start = 14 + std::size_t(dib) + (compression == 3 && dib == 40 ? 12 : 0);
        if (start + count * std::size_t(paletteEntry) > size) return fail("palette is cut off");
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint8_t* e = d + start + i * std::size_t(paletteEntry);
            palette.insert(palette.end(), {e[2], e[1], e[0]});
            greyPalette = greyPalette && e[0] == e[1] && e[1] == e[2];
        }
    }
    DecodedImage img;
    img.width = int(w);
    img.height = int(h);
    img.channels = bpp <= 8 && greyPalette ? 1 : 3;
    img.bitDepth = 8;
    if (headerOnly) return img;
    checkSize(w, h, maxPixels, subject);
    const std::size_t stride = ((std::size_t(w) * std::size_t(bpp) + 31) / 32) * 4;
    if (dataOffset > size || stride * std::size_t(h) > size - dataOffset)
        return fail("pixel data is cut off");
    img.pixels.resize(std::size_t(w) * std::size_t(h) * std::size_t(img.channels));
    int sh[3], bits[3];
    for (int c = 0; c < 3; ++c) maskShift(masks[c], sh[c], bits[c]);
    for (long y = 0; y < h; ++y) {
        const std::uint8_t* row = d + dataOffset + std::size_t(topDown ? y : h - 1 - y) * stride;
        std::uint8_t* out =
            img.pixels.data() + std::size_t(y) * std::size_t(w) * std::size_t(img.channels);
        for (long x = 0; x < w; ++x) {
            std::uint8_t rgb[3];
            if (bpp <= 8) {
                const std::size_t bit = std::size_t(x) * std::size_t(bpp);
                const unsigned idx = (row[bit / 8] >> (8 - bpp - bit % 8)) & ((1u << bpp) - 1u);
                if (idx * 3 + 2 >= palette.size())
                    return fail("pixel index " + std::to_string(idx) + " is beyond the palette");
                std::memcpy(rgb, &palette[idx * 3], 3);
            } else if (bpp == 24) {
                rgb[0] = row[x * 3 + 2], rgb[1] = row[x * 3 + 1], rgb[2] = row[x * 3];
            } else {
                const std::uint32_t v = bpp == 16 ? le16(row + x * 2) : le32(row + x * 4);
                for (int c = 0; c < 3; ++c) {
                    const std::uint32_t raw = bits[c] ? (v & masks[c]) >> sh[c] : 0;
                    const std::uint32_t maxv =
                        bits[c] ? (bits[c] >= 32 ? 0xFFFFFFFFu : (1u << bits[c]) - 1u) : 1u;
                    rgb[c] =
                        std::uint8_t(bits[c] ? (std::uint64_t(raw) * 255u + maxv / 2) / maxv : 0);
                }
            }
            if (img.channels == 1)
                out[x] = rgb[0];
            else
                std::memcpy(out + x * 3, rgb, 3);
        }
    }
    return img;
}

}  // namespace

ImageFormat imageFormatOf(const std::uint8_t* d, std::size_t n) {
    if (n >= 8 && std::memcmp(d, "\x89PNG\r\n\x1a\n", 8) == 0) return ImageFormat::Png;
    if (n >= 3 && d[0] == 0xFF && d[1] == 0xD8 && d[2] == 0xFF) return ImageFormat::Jpeg;
    if (n >= 4 && (std::memcmp(d, "II*\0", 4) == 0 || std::memcmp(d, "MM\0*", 4) == 0 ||
                   std::memcmp(d, "II+\0", 4) == 0 || std::memcmp(d, "MM\0+", 4) == 0)) {
        return ImageFormat::Tiff;
    }
    if (n >= 2 && d[0] == 'B' && d[1] == 'M') return ImageFormat::Bmp;
    return ImageFormat::Unknown;
}

namespace {
DecodedImage decodeAny(const std::uint8_t* data, std::size_t size, const std::string& subject,
                       std::size_t maxPixels, bool headerOnly) {
    switch (imageFormatOf(data, size)) {
        case ImageFormat::Png:
            return decodePng(data, size, subject, maxPixels, headerOnly);
        case ImageFormat::Jpeg:
            return decodeJpeg(data, size, subject, maxPixels, headerOnly);
        case ImageFormat::Tiff:
            return decodeTiff(data, size, subject, maxPixels, headerOnly);
        case ImageFormat::Bmp:
            return decodeBmp(data, size, subject, maxPixels, headerOnly);
        case ImageFormat::Unknown:
            break;
    }
    throw Error(subject, "not a PNG, JPEG, TIFF or BMP image");
}
}  // namespace

ImageInfo probeImage(const std::uint8_t* data, std::size_t size, const std::string& subject) {
    const DecodedImage d = decodeAny(data, size, subject, 0, true);
    // The range check alone (no budget yet): the stack's grid is sized from this.
    checkSize(d.width, d.height, std::numeric_limits<std::size_t>::max(), subject);
    return {d.width, d.height, d.channels, d.bitDepth};
}

DecodedImage decodeImage(const std::uint8_t* data, std::size_t size, const std::string& subject,
                         std::size_t maxPixels) {
    return decodeAny(data, size, subject, maxPixels, false);
}

}  // namespace diaphane::io
