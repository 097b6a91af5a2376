#pragma once
// A dense row-major image, the currency between stages. Row 0 is the top of the picture.

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace origamic {

template <typename T>
struct Raster {
    int width = 0;
    int height = 0;
    std::vector<T> pixels;

    Raster() = default;
    Raster(int w, int h, T fill = T{}) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}

    bool empty() const { return pixels.empty(); }
    bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
    T& at(int x, int y)
    {
        assert(contains(x, y));
        return pixels[index(x, y)];
    }
    const T& at(int x, int y) const
    {
        assert(contains(x, y));
        return pixels[index(x, y)];
    }
    T* data() { return pixels.data(); }
    const T* data() const { return pixels.data(); }
    bool operator==(const Raster&) const = default;
};

/// One past the last of the pixels equal to row[c] from c on, before `end`: the layout's scans
/// walk runs of one label, mostly long empty ones, so 16 pixels are compared at once (the compiler
/// vectorises the fixed block) before the last few one by one.
template <typename T>
int runEnd(const T* row, int c, int end)
{
    const T v = row[c];
    for (++c; c + 16 <= end; c += 16) {
        T diff = 0;
        for (int k = 0; k < 16; ++k) diff |= static_cast<T>(row[c + k] ^ v);
        if (diff != 0) break;
    }
    while (c < end && row[c] == v) ++c;
    return c;
}

/// The first column from c on, before `end`, where rows a and b differ (end if none), 16 at a time
/// as runEnd.
template <typename T>
int firstDifference(const T* a, const T* b, int c, int end)
{
    for (; c + 16 <= end; c += 16) {
        T diff = 0;
        for (int k = 0; k < 16; ++k) diff |= static_cast<T>(a[c + k] ^ b[c + k]);
        if (diff != 0) break;
    }
    while (c < end && a[c] == b[c]) ++c;
    return c;
}

using Mask = Raster<std::uint8_t>;      ///< 0 or 1 (or 0/255 when written as an image).
using LabelMap = Raster<std::int32_t>;  ///< 0 = background, 1..N = a piece, segment or layer.
using FloatMap = Raster<float>;

/// A label map's pixels in row-major order as runs of one label (label, length): what is kept of a
/// raster that waits, at a small part of its memory (a 2048² view's labels are 16 MB as pixels).
using LabelRuns = std::vector<std::pair<std::int32_t, std::int32_t>>;

inline LabelRuns packRuns(const LabelMap& m)
{
    // Counted first: a vector grown by doubling would leave holes between the rasters' blocks.
    const int n = static_cast<int>(m.pixels.size());
    std::size_t count = 0;
    for (int i = 0; i < n; i = runEnd(m.data(), i, n)) ++count;
    LabelRuns runs;
    runs.reserve(count);
    for (int i = 0; i < n;) {
        const int e = runEnd(m.data(), i, n);
        runs.emplace_back(m.pixels[static_cast<std::size_t>(i)], e - i);
        i = e;
    }
    return runs;
}

/// The pixels of `m` (its width and height already set) from packRuns's runs.
inline void unpackRuns(const LabelRuns& runs, LabelMap& m)
{
    m.pixels.resize(static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height));
    auto out = m.pixels.begin();
    for (const auto& [label, length] : runs) out = std::fill_n(out, length, label);
}

/// N label maps waiting as runs while their pixels are not read: a copy (keep) or the maps' own pixels
/// released (park: their width and height stay), unpacked into the same maps when needed again.
template <std::size_t N> struct PackedMaps {
    std::array<LabelRuns, N> runs;

    void keep(const std::array<const LabelMap*, N>& maps)
    {
        for (std::size_t i = 0; i < N; ++i) runs[i] = packRuns(*maps[i]);
    }
    void park(const std::array<LabelMap*, N>& maps)
    {
        for (std::size_t i = 0; i < N; ++i) {
            runs[i] = packRuns(*maps[i]);
            std::vector<std::int32_t>().swap(maps[i]->pixels);  // freed, not just emptied
        }
    }
    void unpack(const std::array<LabelMap*, N>& maps) const
    {
        for (std::size_t i = 0; i < N; ++i) unpackRuns(runs[i], *maps[i]);
    }
    std::size_t runCount() const
    {
        std::size_t n = 0;
        for (const LabelRuns& r : runs) n += r.size();
        return n;
    }
};

/// N label maps parked for a scope: their pixels come back when it ends, however it ends, unless
/// `dismiss` says the maps were replaced meanwhile.
template <std::size_t N> class ParkedMaps {
public:
    explicit ParkedMaps(const std::array<LabelMap*, N>& maps) : maps_(maps) { runs_.park(maps_); }
    ~ParkedMaps()
    {
        if (!dismissed_) runs_.unpack(maps_);
    }
    ParkedMaps(const ParkedMaps&) = delete;
    ParkedMaps& operator=(const ParkedMaps&) = delete;
    void dismiss() { dismissed_ = true; }

private:
    std::array<LabelMap*, N> maps_;
    PackedMaps<N> runs_;
    bool dismissed_ = false;
};

} // namespace origamic
