#include "Jpeg2000.h"

#include <openjpeg.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "core/Error.h"

namespace diaphane::io {
namespace {

struct Memory {
    const std::uint8_t* data;
    std::size_t size;
    std::size_t pos;
};

OPJ_SIZE_T readFn(void* buffer, OPJ_SIZE_T n, void* user) {
    auto* m = static_cast<Memory*>(user);
    if (m->pos >= m->size) return OPJ_SIZE_T(-1);
    const std::size_t k = std::min<std::size_t>(n, m->size - m->pos);
    std::memcpy(buffer, m->data + m->pos, k);
    m->pos += k;
    return k;
}

OPJ_OFF_T skipFn(OPJ_OFF_T n, void* user) {
    auto* m = static_cast<Memory*>(user);
    if (n < 0) {
        const std::size_t back = std::min<std::size_t>(std::size_t(-n), m->pos);
        m->pos -= back;
        return -OPJ_OFF_T(back);
    }
    const std::size_t k = std::min<std::size_t>(std::size_t(n), m->size - m->pos);
    m->pos += k;
    return OPJ_OFF_T(k);
}

OPJ_BOOL seekFn(OPJ_OFF_T n, void* user) {
    auto* m = static_cast<Memory*>(user);
    if (n < 0 || std::size_t(n) > m->size) return OPJ_FALSE;
    m->pos = std::size_t(n);
    return OPJ_TRUE;
}

void errorFn(const char* msg, void* user) {
    auto* s = static_cast<std::string*>(user);
    if (s->empty()) {
        *s = msg ? msg : "error";
        while (!s->empty() && (s->back() == '\n' || s->back() == ' ')) s->pop_back();
    }
}

void quietFn(const char*, void*) {}

struct CodecDeleter {
    void operator()(opj_codec_t* c) const { opj_destroy_codec(c); }
};
struct StreamDeleter {
    void operator()(opj_stream_t* s) const { opj_stream_destroy(s); }
};
struct ImageDeleter {
    void operator()(opj_image_t* i) const { opj_image_destroy(i); }
};

}  // namespace

Jpeg2000Image decodeJpeg2000(const std::uint8_t* data, std::size_t size, int expectWidth,
                             int expectHeight, int expectComponents, const std::string& subject) {
    static const std::uint8_t kJp2[] = {0, 0, 0, 0x0C, 'j', 'P', ' ', ' '};
    static const std::uint8_t kJ2k[] = {0xFF, 0x4F, 0xFF, 0x51};
    OPJ_CODEC_FORMAT format;
    if (size >= 8 && std::memcmp(data, kJp2, 8) == 0) {
        format = OPJ_CODEC_JP2;  // non-conformant but seen: a JP2 file inside DICOM
    } else if (size >= 4 && std::memcmp(data, kJ2k, 4) == 0) {
        format = OPJ_CODEC_J2K;
    } else {
        throw Error(subject, "JPEG 2000 data does not start with a codestream marker");
    }
    Memory mem{data, size, 0};
    std::unique_ptr<opj_stream_t, StreamDeleter> stream(opj_stream_create(1 << 16, OPJ_TRUE));
    std::unique_ptr<opj_codec_t, CodecDeleter> codec(opj_create_decompress(format));
    if (!stream || !codec) throw Error(subject, "cannot start the JPEG 2000 decoder");
    opj_stream_set_user_data(stream.get(), &mem, nullptr);
    opj_stream_set_user_data_length(stream.get(), size);
    opj_stream_set_read_function(stream.get(), readFn);
    opj_stream_set_skip_function(stream.get(), skipFn);
    opj_stream_set_seek_function(stream.get(), seekFn);
    std::string message;
    opj_set_error_handler(codec.get(), errorFn, &message);
    opj_set_warning_handler(codec.get(), quietFn, nullptr);
    opj_set_info_handler(codec.get(), quietFn, nullptr);
    opj_dparameters_t params;
    opj_set_default_decoder_parameters(&params);
    if (!opj_setup_decoder(codec.get(), &params)) {
        throw Error(subject, "cannot set up the JPEG 2000 decoder");
    }
    auto fail = [&](const char* what) {
        throw Error(subject, std::string(what) + (message.empty() ? "" : ": " + message));
    };
    opj_image_t* raw = nullptr;
    if (!opj_read_header(stream.get(), codec.get(), &raw)) {
        if (raw) opj_image_destroy(raw);
        fail("corrupt JPEG 2000 header");
    }
    std::unique_ptr<opj_image_t, ImageDeleter> image(raw);
    const long w = long(image->x1) - long(image->x0), h = long(image->y1) - long(image->y0);
    if (w != expectWidth || h != expectHeight || int(image->numcomps) != expectComponents) {
        throw Error(subject, "JPEG 2000 image is " + std::to_string(w) + "x" + std::to_string(h) +
                                 " with " + std::to_string(image->numcomps) +
                                 " components, the DICOM header declares " +
                                 std::to_string(expectWidth) + "x" + std::to_string(expectHeight) +
                                 " with " + std::to_string(expectComponents));
    }
    for (OPJ_UINT32 c = 0; c < image->numcomps; ++c) {
        const opj_image_comp_t& comp = image->comps[c];
        if (comp.dx != 1 || comp.dy != 1 || comp.prec < 1 || comp.prec > 31) {
            throw Error(subject, "JPEG 2000 component " + std::to_string(c) +
                                     " is subsampled or has " + std::to_string(comp.prec) +
                                     " bits, which DICOM does not allow");
        }
    }
    if (!opj_decode(codec.get(), stream.get(), image.get())) fail("corrupt JPEG 2000 data");
    if (!opj_end_decompress(codec.get(), stream.get())) fail("corrupt end of JPEG 2000 data");

    Jpeg2000Image out;
    out.width = int(w);
    out.height = int(h);
    out.components = int(image->numcomps);
    out.precision = int(image->comps[0].prec);
    out.isSigned = image->comps[0].sgnd != 0;
    const std::size_t pixels = std::size_t(w) * std::size_t(h);
    out.samples.resize(pixels * std::size_t(out.components));
    for (int c = 0; c < out.components; ++c) {
        const opj_image_comp_t& comp = image->comps[c];
        if (!comp.data || comp.w != OPJ_UINT32(w) || comp.h != OPJ_UINT32(h)) {
            throw Error(subject, "JPEG 2000 component " + std::to_string(c) + " was not decoded");
        }
        for (std::size_t p = 0; p < pixels; ++p) {
            out.samples[p * std::size_t(out.components) + std::size_t(c)] = comp.data[p];
        }
    }
    return out;
}

}  // namespace diaphane::io
