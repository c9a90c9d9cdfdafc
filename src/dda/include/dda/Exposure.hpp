#pragma once
// Which grains the flow acts on, and the bed shear each one receives. Pure
// geometry: no mesh, no OpenFOAM; the adapter (src/ddaFoamCoupling/coupling) feeds it
// the bed faces.
//
// Frame. The bed has a unit normal n = (nx, ny) in the disc plane, pointing into the fluid
// (default: against gravity), and the tangent t = (ny, -nx) (n = (0,1) gives t = (1,0)). A point
// p has the bed coordinate s = p.t and the height h = p.n.
//
// Exposure. Seen from the fluid along -n, the assembly's outline is the upper envelope
//     H(s) = max_i  h_i + sqrt(r_i^2 - (s - s_i)^2)     over the discs with |s - s_i| <= r_i.
// Disc i is exposed where it is the maximiser; its exposed set E_i is a union of s-intervals
// and its exposed width |E_i| their total length. Fixed discs take part like free ones.
// Computed exactly: the owner of H can only change at an end of a disc's span (s_i +- r_i) or
// where two circles cross, so these s are the breakpoints; between two consecutive breakpoints
// the owner is the highest disc at the midpoint (ties: the lower index). Discs that lie
// strictly below a lower bound of the envelope over their whole span are dropped first
// (columns of width r_min/4; exact, no disc that could own a point is dropped); pairs and
// owners of the rest are found through a bucket grid of width 2 r_max along s.
//
// Mapping (bed faces -> discs). A bed face f, with area A_f, shear vector tau_f and span
// [s0_f, s1_f] (the extent of its points projected on t), gives disc i the weight
//     w_fi = A_f |[s0_f, s1_f] ∩ E_i| / (s1_f - s0_f),
// i.e. its area shared out in proportion to the part of its span over each exposed disc (the
// faces "above" the disc along n). A disc's shear is the weighted mean
//     tau_i = sum_f w_fi tau_f / sum_f w_fi,
// so a face wholly above one disc counts with its full area, one that straddles two is split,
// and a disc narrower than a face still gets the shear of the face over it. Face parts over a
// gap of the envelope count for no disc. The sums are additive over faces, hence over
// processors: each rank adds its own faces, then the sums are reduced.
//
// Periodic bed (setPeriod): the bed coordinate is periodic with period L from s_p. The
// envelope is that of the discs and of their images s_i -+ L wherever a disc's span crosses
// an end, kept over [s_p, s_p + L) only (segments clipped there; an image's piece is owned by
// its disc). A bed face near one end then sees the discs near the other, and a disc on the
// seam has the exposed width and the faces it would have in the middle.
//
// Polygons (update with polygons): the grains are the bodies of BedBodies.hpp, discs first,
// then polygons; every index below (EnvelopeSegment::disc, exposedWidth, the mapping's sums)
// is a body index. A convex polygon's outline seen from the fluid is its upper chain, the
// largest h of its points at each s,
//     H_p(s) = max { p.n : p in the polygon, p.t = s }     (concave and piecewise linear),
// and it enters the envelope as a disc's arc does: H(s) = max over the bodies, the polygon
// exposed where it is the maximiser, |E_p| its exposed width. The breakpoints add the polygon's
// vertices (where H_p changes slope) and the crossings of its edges with the other bodies'
// outlines (edge-circle roots of a quadratic, edge-edge intersections), so the envelope stays
// exact. Polygons are never dropped by the burying pass (nor do they raise its bounds: fewer
// dropped discs, the same envelope). No periodic bed with polygons (the World refuses a period
// with polygons).

#include "dda/Disc.hpp"
#include "dda/PolygonBody.hpp"

#include <vector>

namespace dda {

//! One piece of the upper envelope: [s0, s1] along t, owned by disc (-1: no disc below).
struct EnvelopeSegment
{
    double s0;  //!< [m]
    double s1;  //!< [m], > s0
    int disc;   //!< body index (discs, then polygons: BedBodies.hpp), -1 for a gap
};

//! The upper arc of a disc that owns a segment: its centre (s, h) [m] in the envelope's frame
//! and its radius r [m], what height() reads over the disc's segments.
struct EnvelopeCircle
{
    int disc;   //!< body index (the caller's numbering)
    double s;   //!< [m] (in the period when periodic)
    double h;   //!< [m]
    double r;   //!< [m]
};

class Exposure
{
public:
    //! Unit bed normal (nx, ny), into the fluid; it is normalised here. Throws dda::Error
    //! when it is zero or not finite.
    Exposure(double nx, double ny);

    //! Makes the bed coordinate periodic: period length [m] > 0 from origin [m] (in s).
    //! Throws dda::Error when the length is not > 0 and finite.
    void setPeriod(double origin, double length);
    bool periodic() const { return periodLength_ > 0.0; }
    double periodOrigin() const { return periodOrigin_; }   //!< [m] (in s)
    double periodLength() const { return periodLength_; }   //!< [m], 0: not periodic

    //! Recomputes the envelope of discs (all of them, fixed included).
    void update(const std::vector<Disc>& discs);

    //! The same over the discs with inBed[i] != 0 only (BedMembership::inBed(): grains in
    //! flight neither make the envelope nor are exposed); an empty mask takes every disc.
    //! Throws dda::Error when a non-empty mask is not of the discs' size.
    void update(const std::vector<Disc>& discs, const std::vector<char>& inBed);

    //! The envelope of discs and polygons (the bodies of BedBodies.hpp: discs, then
    //! polygons), over those with inBed[b] != 0 (an empty mask takes every body). Without
    //! polygons it is the update above, to the bit. Throws dda::Error when a non-empty mask is
    //! not of the bodies' size, or for polygons on a periodic bed.
    void update(const std::vector<Disc>& discs, const std::vector<PolygonBody>& polygons,
                const std::vector<char>& inBed);

    double nx() const { return nx_; }
    double ny() const { return ny_; }
    double tx() const { return ny_; }   //!< tangent t = (ny, -nx)
    double ty() const { return -nx_; }
    double s(double x, double y) const { return x*tx() + y*ty(); }  //!< [m]
    double h(double x, double y) const { return x*nx_ + y*ny_; }    //!< [m]

    //! The envelope, sorted and contiguous from the leftmost to the rightmost disc edge,
    //! neighbouring segments of the same owner merged.
    const std::vector<EnvelopeSegment>& segments() const { return segments_; }

    //! |E_i| [m] per body (0: buried).
    const std::vector<double>& exposedWidth() const { return width_; }
    bool exposed(int i) const { return width_[i] > 0.0; }
    int nExposed() const;

    //! H(s) [m], the height of the envelope along n at bed coordinate s; -infinity where no
    //! disc is below (a gap, or beyond the assembly). Periodic: s taken into the period.
    //! Throws dda::Error after assemble() without the owners' circles (the pieces carry no
    //! discs' frame).
    double height(double s) const;

    //! The envelope over [lo, hi] [m]: the segments clipped there, those of positive length
    //! kept, owners renumbered through ids (ids[i]: body i's index in the caller's numbering;
    //! empty: its own indices). Why it is the whole scene's there when this update() was over a
    //! subset: H(s) is decided by the bodies whose span reaches s, so a subset holding every
    //! body whose centre is within its radius of [lo, hi] has the breakpoints of the whole
    //! scene there (and maybe more, of bodies the burying pass keeps for lack of the others,
    //! which split an interval without changing its owner) and the same owner at each point
    //! (ties: the lower index, which an increasing ids keeps).
    std::vector<EnvelopeSegment> piece(double lo, double hi,
                                       const std::vector<int>& ids = std::vector<int>()) const;

    //! The envelope made of pieces that tile it (any order, disjoint): sorted along s, the
    //! neighbours of the same owner that meet joined, the widths of nBodies bodies summed
    //! as update() sums them, so that the pieces of update()'s envelope of the whole scene
    //! give it back to the bit (segments, widths). height() is then unavailable. Throws
    //! dda::Error for an owner outside [-1, nBodies) or overlapping pieces.
    void assemble(std::vector<EnvelopeSegment> pieces, std::size_t nBodies);

    //! Disc i's circle from the last update(), named id (the caller's numbering), for the
    //! owners of a piece. Throws dda::Error after assemble(), for a polygon or an i out of
    //! range.
    EnvelopeCircle circle(int i, int id) const;

    //! assemble() with the circles of the pieces' owners (any order; more may be given, a
    //! disc's given again with each of its pieces): height() is then the one of update()'s
    //! envelope of the whole scene to the bit, when each circle is the whole scene's (the
    //! same disc's state). Throws dda::Error as assemble(), for two different circles of one
    //! disc, or when an owner has none.
    void assemble(std::vector<EnvelopeSegment> pieces, std::size_t nBodies,
                  std::vector<EnvelopeCircle> circles);

    //! Calls f(disc, length) for each disc with length = |[s0, s1] ∩ E_disc| > 0, in order
    //! of s. O(log M + overlapping segments).
    template<class F>
    void forEachOverlap(double s0, double s1, F&& f) const;

private:
    double nx_, ny_;
    double periodOrigin_ = 0.0, periodLength_ = 0.0;   // along s; length 0: not periodic
    bool framed_ = true;        // cs_, ch_, r_ are those of segments_ (false after assemble)
    std::vector<EnvelopeCircle> circles_;   // after assemble: the owners', sorted by disc
    std::vector<EnvelopeSegment> segments_;
    std::vector<double> width_;
    std::vector<double> cs_, ch_, r_;   // discs in the (s, h) frame, from the last update
                                        // (then their periodic images)
    std::vector<int> discOf_;           // body of each entry of cs_ (an image: its disc)
    // polygons: entry -> first vertex in ps_/ph_ (-1: a disc), vertex count; the vertices
    // (ccw) in the (s, h) frame
    std::vector<int> polyFirst_, polyCount_;
    std::vector<double> ps_, ph_;

    // work space
    std::vector<double> breaks_;
    std::vector<int> order_;
    std::vector<std::vector<int>> buckets_;

    std::size_t firstSegmentEndingAfter(double s) const;
    void addPeriodicImages();
    //! Entries nDiscs.. of cs_, ch_, r_ (sized already): the polygons' centroids, bounding
    //! radii (their s-span lies within cs -+ r, which the buckets and the pair search need)
    //! and vertices
    void addPolygonEntries(const std::vector<PolygonBody>& polygons, int nDiscs);
    bool isPolygonEntry(int i) const { return !polyFirst_.empty() && polyFirst_[i] >= 0; }
    //! H_p(s) of polygon entry i [m]; -infinity outside its span
    double polygonTop(int i, double s) const;
    //! The s of every crossing of polygon entry i's edges with entry j's outline
    void addPolygonCrossings(int i, int j);
    //! Appends [s0, s1] of owner to the segments (clipped to the period, merged with the
    //! last one when it is the same owner's and they meet).
    void addSegment(double s0, double s1, int owner);
};


//! Per-disc sums of the mapping, laid out for one reduction over processors:
//! sums[4 i] = sum_f w_fi [m^2], sums[4 i + 1 + c] = sum_f w_fi tau_f,c (c = x, y, z).
//! Adds face (area [m^2], span [s0, s1] [m], shear tau [any unit]) of one bed face.
//! A face with s1 - s0 below 1e-12 of its area's square root counts as the point s0.
void addBedFace(const Exposure& exposure, double s0, double s1, double area,
                double tauX, double tauY, double tauZ, std::vector<double>& sums);


// ---------------------------------------------------------------------------------------------

template<class F>
void Exposure::forEachOverlap(double s0, double s1, F&& f) const
{
    for (std::size_t k = firstSegmentEndingAfter(s0); k < segments_.size(); ++k)
    {
        const EnvelopeSegment& seg = segments_[k];
        if (seg.s0 >= s1) break;
        const double a = seg.s0 > s0 ? seg.s0 : s0;
        const double b = seg.s1 < s1 ? seg.s1 : s1;
        if (seg.disc >= 0 && b > a) f(seg.disc, b - a);
    }
}

} // namespace dda
