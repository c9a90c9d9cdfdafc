/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "polygonDictionaries.H"
#include "ddaDictionaries.H"
#include "IOstreams.H"
#include "OSspecific.H"
#include "vector2D.H"

#include "dda/Error.hpp"
#include "dda/polygons/PolygonIo.hpp"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using Foam::ddaFoam::entryStream;

//- One element of the list form, checked; index for the messages.
dda::PolygonBody readOnePolygon(const dictionary& pd, const label index)
{
    const word who = "Entry 'polygons', element " + Foam::name(index);
    List<vector2D> v(pd.get<List<vector2D>>("vertices"));
    if (v.size() < 3)
    {
        FatalIOErrorInFunction(entryStream(pd, "vertices"))
            << who << ": 'vertices' " << v << " has " << v.size()
            << " vertices; a polygon needs at least 3" << exit(FatalIOError);
    }
    for (const vector2D& p : v)
    {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        {
            FatalIOErrorInFunction(entryStream(pd, "vertices"))
                << who << ": 'vertices' " << v << " must be finite"
                << exit(FatalIOError);
        }
    }

    // Signed area (shoelace about the first vertex): zero -> error,
    // negative (clockwise) -> reverse the list, with a note.
    scalar a2 = 0, size = 0;
    for (label j = 1; j + 1 < v.size(); ++j)
    {
        const vector2D p = v[j] - v[0], q = v[j + 1] - v[0];
        a2 += p.x()*q.y() - p.y()*q.x();
    }
    for (const vector2D& p : v) size = max(size, mag(p - v[0]));
    if (!(mag(a2) > 1e-12*size*size))
    {
        FatalIOErrorInFunction(entryStream(pd, "vertices"))
            << who << ": 'vertices' " << v << " enclose zero area ("
            << 0.5*a2 << " m^2)" << exit(FatalIOError);
    }
    if (a2 < 0)
    {
        Info<< "Note: " << who << ": 'vertices' are clockwise; taken in the"
            << " reverse (counter-clockwise) order" << endl;
        List<vector2D> r(v.size());
        forAll(v, j) r[j] = v[v.size() - 1 - j];
        v.transfer(r);
    }

    const scalar rho = pd.get<scalar>("rho");
    if (!(rho > 0) || !std::isfinite(rho))
    {
        FatalIOErrorInFunction(entryStream(pd, "rho"))
            << who << ": 'rho' (density [kg/m^3]) must be > 0, found " << rho
            << exit(FatalIOError);
    }
    const bool fixed = pd.getOrDefault<bool>("fixed", false);

    std::vector<dda::Point2> pts;
    for (const vector2D& p : v) pts.push_back({p.x(), p.y()});
    try
    {
        return dda::makePolygon(pts, rho, fixed);
    }
    catch (const dda::Error& e)
    {
        // what is left: not strictly convex (or coinciding vertices)
        FatalIOErrorInFunction(entryStream(pd, "vertices"))
            << who << ": 'vertices' " << v << ": " << e.what()
            << exit(FatalIOError);
    }
    return dda::PolygonBody();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::ddaFoam::validEntries& Foam::ddaFoam::polygonEntries()
{
    static const validEntries list
    (
        "polygon",
        {
            {"vertices", mandatory, "m",
                "((x y) ...): at least 3, strictly convex; clockwise lists are"
                " reversed"},
            {"rho", mandatory, "kg/m^3", "density, > 0"},
            {"fixed", "no", "", "a fixed body"},
        }
    );
    return list;
}


const Foam::ddaFoam::validEntries& Foam::ddaFoam::polygonsFileEntries()
{
    static const validEntries list
    (
        "polygons",
        {
            {"file", mandatory, "",
                "a polygons.csv (the <time>/polygons.csv format), relative to"
                " the case"},
        }
    );
    return list;
}


std::vector<dda::PolygonBody> Foam::ddaFoam::readPolygons
(
    const dictionary& dict,
    const fileName& casePath
)
{
    std::vector<dda::PolygonBody> polygons;
    if (dict.isDict("polygons"))
    {
        const dictionary& pd = dict.subDict("polygons");
        fileName file = pd.get<fileName>("file");
        file.expand();
        if (!file.isAbsolute()) file = casePath/file;
        if (!isFile(file))
        {
            FatalIOErrorInFunction(entryStream(pd, "file"))
                << "Entry 'polygons': 'file' " << file << " not found"
                << exit(FatalIOError);
        }
        try
        {
            polygons = dda::readPolygonsCsv(file);
        }
        catch (const dda::Error& e)
        {
            FatalIOErrorInFunction(entryStream(pd, "file"))
                << "Entry 'polygons': reading " << file << ": " << e.what()
                << exit(FatalIOError);
        }
        return polygons;
    }

    List<dictionary> list(dict.get<List<dictionary>>("polygons"));
    if (list.empty())
    {
        FatalIOErrorInFunction(entryStream(dict, "polygons"))
            << "Entry 'polygons' is an empty list; remove it for a scene of"
            << " discs only" << exit(FatalIOError);
    }
    forAll(list, i)
    {
        polygons.push_back(readOnePolygon(list[i], i));
    }
    return polygons;
}


// ************************************************************************* //
