// The raster helpers the layout's scans run on, against the one-pixel-at-a-time loops they replaced.
#include "common/Raster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

using namespace origamic;

namespace {

template <typename T>
int naiveRunEnd(const std::vector<T>& row, int c, int end)
{
    int e = c + 1;
    while (e < end && row[static_cast<std::size_t>(e)] == row[static_cast<std::size_t>(c)]) ++e;
    return e;
}

/// A row of runs 1 to 40 pixels long, so that runs end inside, at and across the 16-pixel blocks.
template <typename T>
std::vector<T> runsRow(std::mt19937& rng, int width)
{
    std::vector<T> row;
    std::uniform_int_distribution<int> length(1, 40), label(0, 3);
    while (static_cast<int>(row.size()) < width) {
        const T v = static_cast<T>(label(rng));
        for (int k = length(rng); k > 0 && static_cast<int>(row.size()) < width; --k) row.push_back(v);
    }
    return row;
}

} // namespace

TEST(Raster, RunEndFindsWhereEveryRunEndsAsThePixelLoopDoes)
{
    std::mt19937 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const int width = 1 + trial * 3;
        const std::vector<std::int32_t> row = runsRow<std::int32_t>(rng, width);
        const std::vector<std::uint32_t> unsignedRow(row.begin(), row.end());
        for (int end : {width, width / 2 + 1})
            for (int c = 0; c < end; ++c) {
                ASSERT_EQ(runEnd(row.data(), c, end), naiveRunEnd(row, c, end)) << "width " << width << ", c " << c << ", end " << end;
                ASSERT_EQ(runEnd(unsignedRow.data(), c, end), naiveRunEnd(unsignedRow, c, end));
            }
    }
}

TEST(Raster, RunEndStopsAtTheEndGivenEvenWhenThePixelsBeyondIt)
{
    // A run of one label across the whole row: `end` cuts it, whatever lies after.
    const std::vector<std::int32_t> row(100, 5);
    EXPECT_EQ(runEnd(row.data(), 0, 100), 100);
    EXPECT_EQ(runEnd(row.data(), 0, 37), 37);
    EXPECT_EQ(runEnd(row.data(), 20, 21), 21);
    EXPECT_EQ(runEnd(row.data(), 3, 19), 19);
}

TEST(Raster, FirstDifferenceFindsTheColumnStdMismatchFinds)
{
    std::mt19937 rng(11);
    for (int trial = 0; trial < 200; ++trial) {
        const int width = 1 + trial * 2;
        std::vector<std::int32_t> a = runsRow<std::int32_t>(rng, width), b = a;
        // A few differences, some of them in the same 16-pixel block.
        std::uniform_int_distribution<int> at(0, width - 1);
        for (int k = trial % 4; k > 0; --k) b[static_cast<std::size_t>(at(rng))] += 1;
        for (int c = 0; c < width; ++c) {
            const int expected = static_cast<int>(std::mismatch(a.begin() + c, a.end(), b.begin() + c).first - a.begin());
            ASSERT_EQ(firstDifference(a.data(), b.data(), c, width), expected) << "width " << width << ", c " << c;
        }
    }
}

TEST(Raster, PackedRunsGiveBackEveryPixelAndNoMoreRunsThanLabelChanges)
{
    std::mt19937 rng(13);
    for (int trial = 0; trial < 50; ++trial) {
        const int width = 1 + trial * 7, height = 1 + trial % 9;
        LabelMap m(width, height);
        // Rows of runs, so that runs also go on from one row's end into the next row.
        for (int y = 0; y < height; ++y) {
            const std::vector<std::int32_t> row = runsRow<std::int32_t>(rng, width);
            std::copy(row.begin(), row.end(), m.pixels.begin() + static_cast<std::ptrdiff_t>(m.index(0, y)));
        }
        const LabelRuns runs = packRuns(m);
        std::size_t changes = 1;
        for (std::size_t i = 1; i < m.pixels.size(); ++i) changes += m.pixels[i] != m.pixels[i - 1];
        EXPECT_EQ(runs.size(), changes) << "one run per stretch of one label, rows joined";
        LabelMap back;
        back.width = width;
        back.height = height;
        unpackRuns(runs, back);
        ASSERT_EQ(back, m) << "width " << width << ", height " << height;
    }
    LabelMap empty;
    EXPECT_TRUE(packRuns(empty).empty());
}

TEST(Raster, PackedMapsParkFreesThePixelsAndUnpackGivesThemBack)
{
    std::mt19937 rng(11);
    LabelMap a(37, 23, 0), b(5, 200, 0);
    for (LabelMap* m : {&a, &b})
        for (int y = 0; y < m->height; ++y) {
            const std::vector<std::int32_t> row = runsRow<std::int32_t>(rng, m->width);
            std::copy(row.begin(), row.end(), m->pixels.begin() + static_cast<std::ptrdiff_t>(m->index(0, y)));
        }
    const LabelMap a0 = a, b0 = b;

    PackedMaps<2> copy;
    copy.keep({&a, &b});
    EXPECT_EQ(a, a0);  // keep leaves the maps as they were

    PackedMaps<2> parked;
    parked.park({&a, &b});
    EXPECT_EQ(a.pixels.capacity(), 0u);  // freed, not only emptied
    EXPECT_EQ(b.pixels.capacity(), 0u);
    EXPECT_EQ(a.width, 37);
    EXPECT_EQ(b.height, 200);
    EXPECT_EQ(parked.runCount(), copy.runCount());
    parked.unpack({&a, &b});
    EXPECT_EQ(a, a0);
    EXPECT_EQ(b, b0);

    LabelMap c(37, 23, -1), d(5, 200, -1);  // the copy unpacks into other maps of the same sizes
    copy.unpack({&c, &d});
    EXPECT_EQ(c, a0);
    EXPECT_EQ(d, b0);
}

TEST(Raster, ParkedMapsComeBackAtTheScopesEndUnlessDismissed)
{
    std::mt19937 rng(12);
    LabelMap a(19, 31, 0);
    for (int y = 0; y < a.height; ++y) {
        const std::vector<std::int32_t> row = runsRow<std::int32_t>(rng, a.width);
        std::copy(row.begin(), row.end(), a.pixels.begin() + static_cast<std::ptrdiff_t>(a.index(0, y)));
    }
    const LabelMap a0 = a;
    {
        const ParkedMaps<1> parked({&a});
        EXPECT_EQ(a.pixels.capacity(), 0u);  // waiting as runs
    }
    EXPECT_EQ(a, a0);
    {
        ParkedMaps<1> parked({&a});
        a = LabelMap(3, 4, 7);  // replaced meanwhile: the runs must not overwrite it
        parked.dismiss();
    }
    EXPECT_EQ(a, LabelMap(3, 4, 7));
}
