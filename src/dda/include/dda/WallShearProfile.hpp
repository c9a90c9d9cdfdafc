#pragma once
// The coupled-CFD bed shear over a landform, as a profile for the landform threshold search
// (LandformThreshold.hpp, ShearProfile::wallShear): the coupled solver's wall shear stress over the landform.
//
// Source: the table <time>/bedShear.csv that ddaPisoFoam writes at write times (one row per
// bed face of all ranks: "x,y,z,tauX,tauY,tauZ,area", face centre [m], wall shear stress
// [m^2/s^2] kinematic, the stress of the wall on the fluid, so it points against the flow;
// face area [m^2]), from a run over a heap made by createLandform (crest at x = xCrest, flow
// along +x) with its grains held fixed.
//
// The profile: for every face, its position from the crest in grain diameters and its
// signed friction velocity relative to the approach flow's,
//     xi_f = (x_f - xCrest)/d,
//     f_f  = sign(-tau_x,f) sqrt(|tau_f|) / u*_ref,   u*_ref = sqrt(sum_R A |tau| / sum_R A)
// with R the faces of the reference window refLo <= xi <= refHi (the flat bed upstream of the
// heap, where u*_ref is the u*_0 the Shields number is defined with). f < 0 where the flow
// near the bed runs upstream (the recirculation in the lee of a bedform). A grain at x gets
// u* = u*_0 |f(x/d)| by linear interpolation between face centres (the end values beyond
// the table), and drag along the flow of that sign.
//
// The assumption, stated where it is used (docs/landform.md): the profile of u*/u*_ref over a
// heap of the same shape in grain diameters (same alpha and nBase) is taken to be the same
// at every grain size and every u*_0, i.e. the flow's Reynolds-number dependence over the
// heap is neglected; the coupled run's own d and u* are where it holds exactly.

#include <string>
#include <vector>

namespace dda {

//! One bed face of bedShear.csv (z and tauZ are read and unused: the scene is 2D in x-y)
struct BedShearFace
{
    double x = 0.0, y = 0.0;        //!< face centre [m]
    double tauX = 0.0, tauY = 0.0;  //!< wall shear stress [m^2/s^2], kinematic
    double tauZ = 0.0;              //!< [m^2/s^2]
    double area = 0.0;              //!< [m^2], > 0
};

//! Reads bedShear.csv; throws dda::Error naming the file, the line and the value for a
//! missing file, missing columns, a non-finite number or an area <= 0.
std::vector<BedShearFace> readBedShearCsv(const std::string& path);

struct WallShearProfile
{
    std::vector<double> xi;       //!< (x - xCrest)/d of the face centres, increasing [-]
    std::vector<double> factor;   //!< signed u*/u*_ref at xi [-]
    double uStarRef = 0.0;        //!< of the reference window [m/s]
    std::string source;           //!< where it came from (for messages and headers)

    bool empty() const { return xi.empty(); }
    //! Linear interpolation at xi, the end values outside; 1 for an empty profile.
    double at(double x) const;
    //! The largest |factor| of the table, the lee values (xi > 0) times leeFactor
    double largest(double leeFactor) const;
};

//! The profile of the faces (see the file comment). d > 0 the heap's grain diameter [m],
//! xCrest [m], the reference window [refLo, refHi] in grain diameters from the crest. Throws
//! dda::Error for d <= 0, refLo >= refHi, no face in the window or a zero reference shear.
WallShearProfile makeWallShearProfile(const std::vector<BedShearFace>& faces, double d,
                                      double xCrest, double refLo, double refHi,
                                      const std::string& source = "");

} // namespace dda
