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

\*---------------------------------------------------------------------------*/

#include "divided.H"
#include "DynamicList.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(voidFractionModel, divided, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::unresolvedCoupling::voidFractionModels::divided::divided
(
    const dictionary& dict
)
:
    voidFractionModel(dict)
{
    const label m = dict.getOrDefault<label>("divisions", 4);
    if (m < 2 || m > 10)
    {
        FatalIOErrorInFunction(dict)
            << "divisions " << m << " is outside the accepted range 2 .. 10"
            << exit(FatalIOError);
    }
    const scalar h = 2.0/m;
    DynamicList<vector> pts;
    for (label i = 0; i < m; ++i)
    {
        for (label j = 0; j < m; ++j)
        {
            for (label k = 0; k < m; ++k)
            {
                const vector o
                (
                    (i + 0.5)*h - 1, (j + 0.5)*h - 1, (k + 0.5)*h - 1
                );
                if (magSqr(o) < 1)
                {
                    pts.append(o);
                }
            }
        }
    }
    offsets_.transfer(pts);
    weights_ = scalarList(offsets_.size(), 1.0/offsets_.size());
}

// ************************************************************************* //
