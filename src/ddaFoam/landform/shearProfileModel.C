/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "shearProfileModel.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The type named by shear (the library's default when absent)
Foam::word profileType(const Foam::dictionary& shear)
{
    return shear.getOrDefault<Foam::word>
    (
        "profile",
        dda::toString(dda::PrescribedShear().profile),
        Foam::keyType::LITERAL
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{
    defineTypeNameAndDebug(shearProfileModel, 0);
    defineRunTimeSelectionTable(shearProfileModel, dictionary);
    defineTypeNameAndDebug(libraryShearProfile, 0);
    addNamedToRunTimeSelectionTable
    (
        shearProfileModel, libraryShearProfile, dictionary, uniform
    );
    addNamedToRunTimeSelectionTable
    (
        shearProfileModel, libraryShearProfile, dictionary, crestSpeedUp
    );
    addNamedToRunTimeSelectionTable
    (
        shearProfileModel, libraryShearProfile, dictionary, wallShear
    );
}
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::ddaFoam::shearProfileModel>
Foam::ddaFoam::shearProfileModel::New(const dictionary& shear)
{
    return selectModel<shearProfileModel>
    (
        shear, "profile", profileType(shear), shear
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ddaFoam::libraryShearProfile::libraryShearProfile
(
    const dictionary& shear
)
:
    profile_(dda::ShearProfile::uniform)
{
    // The table holds this class under the library's names only
    dda::parseShearProfile(profileType(shear), profile_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ddaFoam::libraryShearProfile::apply
(
    dda::PrescribedShear& shear
) const
{
    shear.profile = profile_;
    shear.law.reset();
}


// ************************************************************************* //
