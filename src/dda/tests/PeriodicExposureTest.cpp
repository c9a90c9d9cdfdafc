// A periodic bed coordinate (Exposure::setPeriod): a grain on the seam is exposed, and loaded
// by the bed faces, exactly as the same grain in the middle of the bed.
#include "TestScenes.hpp"
#include "dda/Error.hpp"
#include "dda/Exposure.hpp"

#include <gtest/gtest.h>

using namespace ddaTest;

namespace {

// n touching discs of d tiling [0, n d) and one disc of 0.8 d in the hollow above the base
// disc j0 and its left neighbour (j0 = 0: on the seam, between the first and the last disc)
std::vector<dda::Disc> rowWithGrain(int n, double d, int j0)
{
    std::vector<dda::Disc> discs;
    for (int j = 0; j < n; ++j) discs.push_back(disc((j + 0.5)*d, 0.0, d, 2650));
    const double dg = 0.8*d;
    const double y = std::sqrt(std::pow(0.5*(d + dg), 2) - 0.25*d*d);
    discs.push_back(disc(j0*d, y, dg, 2650));
    return discs;
}

// the mapping's weights of uniform bed faces of width h over [0, L)
std::vector<double> faceWeights(const dda::Exposure& e, std::size_t nDiscs, double L, int nFaces)
{
    std::vector<double> sums(4*nDiscs, 0.0);
    const double h = L/nFaces;
    for (int f = 0; f < nFaces; ++f)
        dda::addBedFace(e, f*h, (f + 1)*h, h*1.0, 1.0, 0.0, 0.0, sums);
    return sums;
}

} // namespace

TEST(PeriodicExposure, GrainOnTheSeamIsExposedAndLoadedAsInTheMiddle)
{
    const int n = 16;
    const double d = 0.01, L = n*d;
    dda::Exposure seam(0.0, 1.0), middle(0.0, 1.0);
    seam.setPeriod(0.0, L);
    middle.setPeriod(0.0, L);
    const std::vector<dda::Disc> a = rowWithGrain(n, d, 0), b = rowWithGrain(n, d, n/2);
    seam.update(a);
    middle.update(b);
    const int grain = n;

    // the grain, and the two base discs it sits between
    EXPECT_GT(seam.exposedWidth()[grain], 0.5*d);
    EXPECT_NEAR(seam.exposedWidth()[grain], middle.exposedWidth()[grain], 1e-12);
    EXPECT_NEAR(seam.exposedWidth()[0], middle.exposedWidth()[n/2], 1e-12);
    EXPECT_NEAR(seam.exposedWidth()[n - 1], middle.exposedWidth()[n/2 - 1], 1e-12);
    // the envelope covers the period once: no gap at the ends, nothing counted twice
    double total = 0.0;
    for (double w : seam.exposedWidth()) total += w;
    EXPECT_NEAR(total, L, 1e-12);
    ASSERT_FALSE(seam.segments().empty());
    EXPECT_EQ(seam.segments().front().s0, 0.0);
    EXPECT_EQ(seam.segments().back().s1, L);
    // heights at both ends agree (the seam is invisible), and the top of the grain is there
    EXPECT_NEAR(seam.height(1e-9), seam.height(L - 1e-9), 1e-9);
    EXPECT_NEAR(seam.height(0.0), middle.height(0.5*L), 1e-15);
    EXPECT_NEAR(seam.height(L + 0.25*d), seam.height(0.25*d), 1e-15);

    // the faces over the grain load it alike: faces of d/8 not aligned with the seam's hollow
    const std::vector<double> ws = faceWeights(seam, a.size(), L, 8*n + 3);
    const std::vector<double> wm = faceWeights(middle, b.size(), L, 8*n + 3);
    EXPECT_NEAR(ws[4*grain], seam.exposedWidth()[grain], 1e-12);
    EXPECT_NEAR(wm[4*grain], middle.exposedWidth()[grain], 1e-12);
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) sum += ws[4*i];
    EXPECT_NEAR(sum, L, 1e-12);
}

TEST(PeriodicExposure, WithoutPeriodTheSeamGrainLosesHalfItsFaces)
{
    // the contrast: the same row without a period leaves the grain half outside the bed
    const int n = 16;
    const double d = 0.01, L = n*d;
    dda::Exposure open(0.0, 1.0), ring(0.0, 1.0);
    ring.setPeriod(0.0, L);
    const std::vector<dda::Disc> a = rowWithGrain(n, d, 0);
    open.update(a);
    ring.update(a);
    const std::vector<double> wo = faceWeights(open, a.size(), L, 8*n);
    const std::vector<double> wr = faceWeights(ring, a.size(), L, 8*n);
    EXPECT_NEAR(wo[4*n], 0.5*wr[4*n], 1e-12);
    EXPECT_THROW(ring.setPeriod(0.0, 0.0), dda::Error);
}
