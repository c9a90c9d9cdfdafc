/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::shearProfileModel

Description
    How the friction velocity varies over a landform (landformShields'
    shear { profile; }, dda/LandformThreshold.hpp, dda/ShearProfileLaw.hpp),
    by run-time selection:
    \verbatim
    shear           { profile uniform; }   // uniform | crestSpeedUp | wallShear
    \endverbatim
    The types are those of the constructor table: the library's profiles
    (uniform, crestSpeedUp, wallShear: libraryShearProfile) and any a case's
    libs (...) adds. An unknown type stops the run with OpenFOAM's list of
    the valid ones.

    A profile of one's own, in a library a case loads with libs (...) in
    system/controlDict (tests/userModels builds one):
    \verbatim
        class myProfile : public dda::ShearProfileLaw { ... };

        class myShearProfile : public ddaFoam::shearProfileModel
        {
        public:
            TypeName("myProfile");
            explicit myShearProfile(const dictionary&) {}
            void apply(dda::PrescribedShear& shear) const override
            {
                shear.law = std::make_shared<myProfile>();
            }
        };
        addToRunTimeSelectionTable
        (
            shearProfileModel, myShearProfile, dictionary
        );
    \endverbatim

SourceFiles
    shearProfileModel.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_shearProfileModel_H
#define ddaFoam_shearProfileModel_H

#include "autoPtr.H"
#include "dictionary.H"
#include "typeInfo.H"

#include "modelSelection.H"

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

    //- The table, New() (the type named by the dictionary, the library's
    //- default when absent) and choices() ("a | b | c")
    declareModelSelection(shearProfileModel, shear);

    shearProfileModel() = default;

    virtual ~shearProfileModel() = default;

    //- Sets the profile in the library's settings
    virtual void apply(dda::PrescribedShear& shear) const = 0;

    //- The profile is the coupled solver's bed shear (it needs the
    //- wallShear { } tables)
    virtual bool fromWallShear() const { return false; }
};


//- The library's profiles, one class under each of their names (uniform:
//- the same u* over the whole heap; crestSpeedUp: u* = u*_0 (1 + k zeta) up
//- the stoss face; wallShear: the coupled solver's bed shear over a heap of
//- the same shape, dda/WallShearProfile.hpp): sets
//- dda::PrescribedShear::profile
class libraryShearProfile : public shearProfileModel
{
    dda::ShearProfile profile_;

public:
    TypeName("libraryShearProfile");
    explicit libraryShearProfile(const dictionary& shear);
    void apply(dda::PrescribedShear& shear) const override;
    bool fromWallShear() const override
    {
        return profile_ == dda::ShearProfile::wallShear;
    }
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
