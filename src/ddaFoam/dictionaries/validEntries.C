/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "validEntries.H"
#include "argList.H"
#include "IOstreams.H"
#include "ITstream.H"
#include "PtrList.H"
#include "Switch.H"
#include "token.H"
#include "OSspecific.H"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * //

const char* const Foam::ddaFoam::mandatory = "";


// * * * * * * * * * * * * * * Private Types * * * * * * * * * * * * * * * //

struct Foam::ddaFoam::validEntries::unknownEntry
{
    std::string path;   // the dictionary, from the file's case-relative name
    word key;
    label line;         // -1: not found in the text
    word suggestion;
    wordList valid;
};


//- The file's lines with comments and quoted strings blanked out, for the
//- lines of keywords that OpenFOAM does not keep
struct Foam::ddaFoam::validEntries::fileText
{
    std::vector<std::string> lines;

    explicit fileText(const fileName& file)
    {
        std::ifstream is(file.c_str());
        std::string line;
        bool inBlock = false;
        while (std::getline(is, line))
        {
            std::string code(line.size(), ' ');
            bool inString = false;
            for (size_t i = 0; i < line.size(); ++i)
            {
                const char c = line[i];
                const char next = i + 1 < line.size() ? line[i + 1] : '\0';
                if (inBlock)
                {
                    if (c == '*' && next == '/') { inBlock = false; ++i; }
                }
                else if (inString)
                {
                    if (c == '\\') ++i;
                    else if (c == '"') inString = false;
                }
                else if (c == '/' && next == '/') break;
                else if (c == '/' && next == '*') { inBlock = true; ++i; }
                else if (c == '"') inString = true;
                else code[i] = c;
            }
            lines.push_back(code);
        }
    }

    //- The first line (1-based) at or after from that holds key as a word,
    //- -1 if none
    label find(const word& key, const label from) const
    {
        const auto isWordChar = [](const char c)
        {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
        };
        for (size_t n = std::max<label>(from, 1) - 1; n < lines.size(); ++n)
        {
            const std::string& s = lines[n];
            for
            (
                size_t pos = s.find(key);
                pos != std::string::npos;
                pos = s.find(key, pos + 1)
            )
            {
                const size_t end = pos + key.size();
                if
                (
                    (pos == 0 || !isWordChar(s[pos - 1]))
                 && (end == s.size() || !isWordChar(s[end]))
                )
                {
                    return label(n + 1);
                }
            }
        }
        return -1;
    }
};


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The file a top-level list checks: the dictionary's own name when it is
//- a file (a serial run, the master), else the list's name in the global
//- case (a parallel run's other ranks receive the dictionary as a stream,
//- named "IOstream")
Foam::fileName checkedFile(const Foam::dictionary& dict, const Foam::word& name)
{
    if (dict.name().isAbsolute() && Foam::isFile(dict.name()))
    {
        return dict.name();
    }
    return Foam::argList::envGlobalPath()/name;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::ddaFoam::entryList Foam::ddaFoam::operator+
(
    entryList a,
    const entryList& b
)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}


std::string Foam::ddaFoam::shown(const double value)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%g", value);
    return buf;
}


Foam::label Foam::ddaFoam::editDistance
(
    const std::string& a,
    const std::string& b
)
{
    // Optimal string alignment (restricted Damerau-Levenshtein) distance:
    // d[i][j] between the first i characters of a and the first j of b
    const size_t n = a.size(), m = b.size();
    std::vector<std::vector<label>> d(n + 1, std::vector<label>(m + 1, 0));
    for (size_t i = 0; i <= n; ++i) d[i][0] = label(i);
    for (size_t j = 0; j <= m; ++j) d[0][j] = label(j);
    for (size_t i = 1; i <= n; ++i)
    {
        for (size_t j = 1; j <= m; ++j)
        {
            const label cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min
            ({
                d[i - 1][j] + 1,
                d[i][j - 1] + 1,
                d[i - 1][j - 1] + cost
            });
            if
            (
                i > 1 && j > 1
             && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]
            )
            {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}


void Foam::ddaFoam::entriesOption
(
    int argc,
    char* argv[],
    const std::vector<const validEntries*>& files
)
{
    argList::addBoolOption
    (
        "entries",
        "Print the entries of the dictionaries read (default, unit, meaning;"
        " docs/dictionaries.md) and exit"
    );
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "-entries") == 0)
        {
            for (const validEntries* file : files)
            {
                file->write(Info);
            }
            Info<< flush;
            std::exit(0);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::ddaFoam::validEntries::validEntries
(
    const word& name,
    const entryList& entries
)
:
    name_(name),
    entries_(entries)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

const Foam::ddaFoam::validEntry* Foam::ddaFoam::validEntries::find
(
    const word& key
) const
{
    for (const validEntry& e : entries_)
    {
        if (e.key == key) return &e;
    }
    return nullptr;
}


Foam::wordList Foam::ddaFoam::validEntries::keys() const
{
    wordList k(entries_.size());
    forAll(k, i) k[i] = entries_[i].key;
    return k;
}


Foam::word Foam::ddaFoam::validEntries::closest(const word& key) const
{
    // The same word in another case first (nd: nD, not d)
    const auto lower = [](std::string s)
    {
        for (char& c : s) c = std::tolower(static_cast<unsigned char>(c));
        return s;
    };
    for (const validEntry& e : entries_)
    {
        if (lower(e.key) == lower(key)) return e.key;
    }

    word best;
    label bestDistance = max(label(2), label(key.size())/3) + 1;
    for (const validEntry& e : entries_)
    {
        const label dist = editDistance(key, e.key);
        if (dist < bestDistance)
        {
            best = e.key;
            bestDistance = dist;
        }
    }
    return best;
}


void Foam::ddaFoam::validEntries::collect
(
    const dictionary& dict,
    const std::string& path,
    const fileText& text,
    const label from,
    const bool topLevel,
    std::vector<unknownEntry>& unknown
) const
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (topLevel && (key == "ignoreUnknown" || key == "FoamFile"))
        {
            continue;
        }

        // The line of the keyword: a primitive entry's first token is on
        // it (or just after); a dictionary entry keeps none
        const label line =
            e.isDict() ? text.find(key, from) : e.startLineNumber();

        const validEntry* v = find(key);
        if (!v)
        {
            unknown.push_back({path, key, line, closest(key), keys()});
            continue;
        }

        // A dictionary or a list where the reader wants the other form is
        // for the reader to report, with its own message
        if (v->dict && e.isDict())
        {
            v->dict->collect
            (
                e.dict(), path + '/' + key, text, max(line, from), false,
                unknown
            );
        }
        else if (v->elements && !e.isDict())
        {
            collectList
            (
                e, *v->elements, path + '/' + key, text, max(line, from),
                unknown
            );
        }
    }
}


void Foam::ddaFoam::validEntries::collectList
(
    const entry& e,
    const validEntries& elements,
    const std::string& path,
    const fileText& text,
    const label from,
    std::vector<unknownEntry>& unknown
) const
{
    // ( {..} {..} ) is a List<dictionary>, ( name {..} ... ) a list of
    // entries; anything else is left to the reader
    ITstream& is = e.stream();
    token open(is);
    if (open.isLabel()) is >> open;
    token first;
    if (open.isPunctuation() && open.pToken() == token::BEGIN_LIST)
    {
        is >> first;
    }
    is.rewind();
    if (!open.isPunctuation() || open.pToken() != token::BEGIN_LIST)
    {
        return;
    }

    if (first.isPunctuation() && first.pToken() == token::BEGIN_BLOCK)
    {
        const List<dictionary> list(is);
        is.rewind();
        forAll(list, i)
        {
            const label at = list[i].startLineNumber();
            elements.collect
            (
                list[i], path + '[' + std::to_string(i) + ']', text,
                at > 0 ? at : from, false, unknown
            );
        }
    }
    else if (first.isWord())
    {
        const PtrList<entry> list(is);
        is.rewind();
        for (const entry& el : list)
        {
            if (!el.isDict()) continue;
            const label at = text.find(el.keyword(), from);
            elements.collect
            (
                el.dict(), path + '/' + el.keyword(), text, max(at, from),
                false, unknown
            );
        }
    }
}


void Foam::ddaFoam::validEntries::check(const dictionary& dict) const
{
    // Read first: a bad value stops the run whether or not anything is
    // unknown
    const bool relaxed =
        dict.getOrDefault<Switch>("ignoreUnknown", false, keyType::LITERAL);

    // The list of a file is named after it (constant/ddaProperties)
    const fileName file = checkedFile(dict, name_);
    const fileText text(file);
    std::vector<unknownEntry> unknown;
    collect(dict, name_, text, 1, true, unknown);
    if (unknown.empty()) return;

    OStringStream msg;
    for (const unknownEntry& u : unknown)
    {
        msg << "Unknown entry '" << u.key << "' in dictionary "
            << u.path.c_str();
        if (u.line > 0) msg << " at line " << u.line;
        msg << '.' << nl;
        if (!u.suggestion.empty())
        {
            msg << "    Did you mean '" << u.suggestion << "'?" << nl;
        }
        msg << "    Valid entries:";
        for (const word& k : u.valid) msg << ' ' << k;
        msg << nl;
    }

    if (relaxed)
    {
        WarningInFunction
            << msg.str().c_str()
            << "    (ignoreUnknown yes in " << name_
            << ": the run goes on; nothing reads these entries)" << nl
            << endl;
        return;
    }

    FatalIOError
    (
        FUNCTION_NAME, __FILE__, __LINE__, file, unknown.front().line
    )   << msg.str().c_str()
        << "    (docs/dictionaries.md lists every entry; 'ignoreUnknown yes;'"
        << " at the top of " << name_
        << " makes this a warning)" << nl
        << exit(FatalIOError);
}


void Foam::ddaFoam::validEntries::writeTable
(
    Ostream& os,
    const std::string& path,
    const bool topLevel
) const
{
    // A '|' inside a cell would end it
    const auto cell = [](const std::string& text)
    {
        std::string s;
        for (const char c : text)
        {
            if (c == '|') s += '\\';
            s += c;
        }
        return s;
    };

    os  << nl << "| entry | default | unit | meaning |" << nl
        << "| --- | --- | --- | --- |" << nl;
    for (const validEntry& e : entries_)
    {
        const std::string deflt =
            e.deflt.empty() ? std::string("mandatory") : e.deflt;
        std::string meaning = e.meaning;
        if (e.dict || e.elements)
        {
            meaning += meaning.empty() ? "" : "; ";
            meaning += std::string("see ") + path + '/' + e.key;
        }
        os  << "| `" << e.key << "` | " << cell(deflt).c_str() << " | "
            << cell(e.unit).c_str() << " | " << cell(meaning).c_str() << " |"
            << nl;
    }
    if (topLevel)
    {
        os  << "| `ignoreUnknown` | no | | yes: unknown entries in this file"
            << " are a warning, not an error |" << nl;
    }

    for (const validEntry& e : entries_)
    {
        const std::string subPath = path + '/' + e.key;
        const bool both = e.dict && e.elements;
        if (e.dict)
        {
            os  << nl << "#### " << subPath.c_str()
                << (both ? " (as a dictionary)" : "") << nl;
            e.dict->writeTable(os, subPath, false);
        }
        if (e.elements)
        {
            os  << nl << "#### " << subPath.c_str()
                << " (each element of the list)" << nl;
            e.elements->writeTable(os, subPath, false);
        }
    }
}


void Foam::ddaFoam::validEntries::write(Ostream& os) const
{
    os  << nl << "### " << name_ << nl;
    writeTable(os, name_, true);
}


// ************************************************************************* //
