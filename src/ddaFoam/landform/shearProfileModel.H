/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::shearProfileModel

Description
    How the friction velocity varies over a landform (landformShields'
    shear { profile; }, dda/LandformThreshold.hpp), by run-time selection:
    \verbatim
    shear           { profile uniform; }   // uniform | crestSpeedUp | wallShear
    \endverbatim
    The types are those of the constructor table (uniform, crestSpeedUp,
    wallShear and any a case's libs (...) adds); each sets the library's
    choice in dda::PrescribedShear. An unknown type stops the run with
    OpenFOAM's list of the valid ones. A profile the library does not have
    needs its code in src/dda first: the types choose among the library's.

SourceFiles
    shearProfileModel.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_shearProfileModel_H
#define ddaFoam_shearProfileModel_H

#include "autoPtr.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "typeInfo.H"

#include "dda/LandformThreshold.hpp"

#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class shearProfileModel
{
public:

    //- Runtime type information
    TypeName("shearProfile");

    declareRunTimeSelectionTable
    (
        autoPtr,
        shearProfileModel,
        dictionary,
        (const dictionary& shear),
        (shear)
    );

    shearProfileModel() = default;

    //- The model of 'profile <type>;' of shear (the library's default when
    //- absent)
    static autoPtr<shearProfileModel> New(const dictionary& shear);

    virtual ~shearProfileModel() = default;

    //- The types of the table, sorted, as "a | b | c"
    static std::string choices();

    //- Sets the choice in the library's settings
    virtual void apply(dda::PrescribedShear& shear) const = 0;

    //- The profile is the coupled solver's bed shear (it needs the
    //- wallShear { } tables)
    virtual bool fromWallShear() const { return false; }
};


//- profile uniform: the same u* over the whole heap
class uniformShearProfile : public shearProfileModel
{
public:
    TypeName("uniform");
    explicit uniformShearProfile(const dictionary&) {}
    void apply(dda::PrescribedShear& shear) const override
    {
        shear.profile = dda::ShearProfile::uniform;
    }
};


//- profile crestSpeedUp: u* = u*_0 (1 + k zeta) up the stoss face
class crestSpeedUpShearProfile : public shearProfileModel
{
public:
    TypeName("crestSpeedUp");
    explicit crestSpeedUpShearProfile(const dictionary&) {}
    void apply(dda::PrescribedShear& shear) const override
    {
        shear.profile = dda::ShearProfile::crestSpeedUp;
    }
};


//- profile wallShear: the coupled solver's bed shear over a heap of the
//- same shape (dda/WallShearProfile.hpp)
class wallShearProfile : public shearProfileModel
{
public:
    TypeName("wallShear");
    explicit wallShearProfile(const dictionary&) {}
    void apply(dda::PrescribedShear& shear) const override
    {
        shear.profile = dda::ShearProfile::wallShear;
    }
    bool fromWallShear() const override { return true; }
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
