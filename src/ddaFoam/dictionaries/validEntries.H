/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::validEntries

Description
    The valid entries of one dictionary the project reads, each with its
    default, unit and meaning: the one list from which the unknown-entry
    check of a case's dictionaries and the tables of docs/dictionaries.md
    (the -entries option of every application) are made.

    Where the lists are: next to the reader of the dictionary, in the same
    file (contactEntries() above readContactSettings(), the shieldsCurveDict
    list in shieldsCurve.C, ...); the coupling's lists are in
    couplingEntries.C, in the mesh-free library, apart from their readers. A
    list names every key its reader may read, also those read only in some
    cases (moveBed's keys, the entries of the integrator not chosen): a key
    is valid when some run reads it, whether or not this run does.

    Adding an entry to a dictionary is one line in its list, next to the
    line that reads it:
    \verbatim
        {"normalDamping", "0", "-", "normal damping ratio, in [0, 1)"},
    \endverbatim
    (key, default as written in the dictionary or ddaFoam::mandatory,
    unit ("-" dimensionless, "" for words, switches, files), meaning). A
    sub-dictionary names its own list:
    \verbatim
        {"meshQuality", "", "", "moveBed's mesh check", &meshQualityEntries()},
    \endverbatim
    and a list of dictionaries, ( {..} {..} ) or ( name {..} name {..} ),
    names the list of its elements in the last place. Then rebuild and
    regenerate the tables: tests/dictionaryDocs fails until
    docs/dictionaries.md lists the new entry (tests/dictionaryDocs/Allrun
    -update rewrites them).

    The check (checkEntries, before the reader runs and before any output):
    every entry of the file, recursively through the sub-dictionaries and
    the lists of dictionaries that have lists, must be in its list; an
    unknown one stops the run with a FatalIOError naming the file, the
    dictionary, the entry, its line, the closest valid key (optimal string
    alignment distance: one edit per inserted, deleted, substituted or
    swapped character) and the valid keys.  'ignoreUnknown yes;' at the top
    level of the file turns that into a Warning and the run goes on (the
    entry is read by nothing).

    OpenFOAM keeps no line for the keyword of a dictionary entry (an empty
    one has none at all): its line is found in the file's text, the first
    line from the enclosing dictionary's keyword on that holds the keyword
    as a word outside a comment.

SourceFiles
    validEntries.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_validEntries_H
#define ddaFoam_validEntries_H

#include "dictionary.H"
#include "Ostream.H"
#include "wordList.H"

#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class validEntries;

//- The default of an entry that must be given
extern const char* const mandatory;

//- One valid entry of a dictionary
struct validEntry
{
    //- The keyword
    word key;
    //- The default as written in the dictionary; ddaFoam::mandatory ("")
    //- when the entry must be given
    std::string deflt;
    //- SI unit; "-" dimensionless; "" for words, switches, files, lists
    std::string unit;
    //- What it is, its range or its choices
    std::string meaning;
    //- The entry is a sub-dictionary with these entries
    const validEntries* dict = nullptr;
    //- The entry is a list of dictionaries with these entries
    const validEntries* elements = nullptr;
};

//- Entries of several lists, in order
typedef std::vector<validEntry> entryList;
entryList operator+(entryList a, const entryList& b);

//- A number as a default: "%g"
std::string shown(double value);


class validEntries
{
    // Private data

        //- The dictionary's name as the tables show it: the file
        //  (constant/ddaProperties) or the sub-dictionary (contact)
        word name_;

        entryList entries_;


    // Private Member Functions

        struct unknownEntry;
        struct fileText;

        //- Appends the unknown entries of dict (at path, keyword on line
        //  from of the file) to unknown
        void collect
        (
            const dictionary& dict,
            const std::string& path,
            const fileText& text,
            const label from,
            const bool topLevel,
            std::vector<unknownEntry>& unknown
        ) const;

        //- The elements of the list entry e, each checked with elements
        void collectList
        (
            const entry& e,
            const validEntries& elements,
            const std::string& path,
            const fileText& text,
            const label from,
            std::vector<unknownEntry>& unknown
        ) const;

        //- Writes the table of this list at path, then those of its
        //  sub-dictionaries and lists
        //  (topLevel: with the row of ignoreUnknown)
        void writeTable
        (
            Ostream& os,
            const std::string& path,
            const bool topLevel
        ) const;


public:

    //- name: the file (constant/ddaProperties) or the sub-dictionary
    validEntries(const word& name, const entryList& entries);


    // Member Functions

        const word& name() const { return name_; }
        const entryList& entries() const { return entries_; }

        //- The entry key, nullptr when it is not valid
        const validEntry* find(const word& key) const;

        //- The valid keys, in the list's order
        wordList keys() const;

        //- The valid key closest to key: the same word in another case, else
        //- the fewest edits (optimal string alignment), ""
        //- when none is within max(2, size/3) edits
        word closest(const word& key) const;

        //- Checks the entries of dict, a whole file read with its header
        //- (an IOdictionary), against this list (see the class comment);
        //- this list's name is the file's, relative to the case
        void check(const dictionary& dict) const;

        //- Writes the markdown tables of this file's entries (headings
        //- "### <file>" and "#### <file>: <sub-dictionary path>")
        void write(Ostream& os) const;
};


//- Optimal string alignment distance of a and b (insert, delete,
//- substitute, swap two neighbours: one edit each)
label editDistance(const std::string& a, const std::string& b);

//- The -entries option: adds it to the usage, and when argv holds it prints
//- the tables of files and exits (before the case is looked for)
void entriesOption
(
    int argc,
    char* argv[],
    const std::vector<const validEntries*>& files
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ddaFoam
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
