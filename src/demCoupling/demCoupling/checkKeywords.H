/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 clamfoam project
-------------------------------------------------------------------------------
License
    This file is part of clamfoam, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

Function
    Foam::checkKeywords

Description
    Refuses a keyword of a dictionary that the reader does not know.

    OpenFOAM's lookups (get, getOrDefault, optionalSubDict) never see the
    entries they do not ask for, so a misspelt keyword (\c holdr for
    \c holder) would silently leave its default in force. checkKeywords
    stops with a FatalIOError that names the file, the keyword's line and
    the valid keywords.

    It checks the keywords written in the dictionary's own file: the file
    is read again with \c #include and \c $variable expansion off, so the
    parameters that an \c #include'd file brings in for \c $variables are
    not checked, and directives (\c #...) pass. With \c coeffs, keywords
    ending in \c Coeffs pass too: the coefficient dictionaries of run-time
    selected models, kept for a model that is not selected, as OpenFOAM
    users do. The master reads; in parallel its error stops every rank.

\*---------------------------------------------------------------------------*/

#ifndef checkKeywords_H
#define checkKeywords_H

#include "dictionary.H"
#include "wordList.H"
#include "IFstream.H"
#include "Pstream.H"
#include "stringOps.H"
#include "OSspecific.H"

namespace Foam
{

inline void checkKeywords
(
    const dictionary& dict,
    const wordList& valid,
    const bool coeffs = false
)
{
    if (!Pstream::master())
    {
        return;
    }

    // The file: dict.name() is file.sub.sub (also for a copy of a
    // sub-dictionary, whose topDict() is itself)
    fileName file(dict.name());
    while (!isFile(file))
    {
        const auto dot = file.rfind('.');
        const auto slash = file.rfind('/');
        if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        {
            return;   // not read from a file
        }
        file.resize(dot);
    }

    // The file as written: no #include, no $variable expansion
    const int oldFlag = entry::disableFunctionEntries;
    entry::disableFunctionEntries = 1;
    IFstream is(file);
    const dictionary raw(is);
    entry::disableFunctionEntries = oldFlag;

    // The same scope in it: dict.name() is file.sub.sub
    const dictionary* d = &raw;
    if (dict.name().size() > file.size())
    {
        const string scope(dict.name().substr(file.size() + 1));
        for (const auto& part : stringOps::split(scope, '.'))
        {
            d = d ? d->findDict(word(part.str(), false)) : nullptr;
        }
    }
    if (!d)
    {
        return;   // not found as written (e.g. a $macro dictionary)
    }

    for (const entry& e : *d)
    {
        const word key(e.keyword());

        if
        (
            valid.found(key) || key == "FoamFile"
         || key[0] == token::HASH || key[0] == token::DOLLAR
         || (coeffs && key.size() > 6 && key.ends_with("Coeffs"))
        )
        {
            continue;
        }

        FatalIOErrorInFunction(dict)
            << "Unknown keyword " << key << " (line " << e.startLineNumber()
            << ") in " << dict.name() << nl << nl
            << "Valid keywords :" << nl << valid
            << (coeffs ? " and <model>Coeffs" : "") << nl
            << exit(FatalIOError);
    }
}

} // End namespace Foam

#endif

// ************************************************************************* //
