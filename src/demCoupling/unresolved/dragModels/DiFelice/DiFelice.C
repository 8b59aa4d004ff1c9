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

#include "DiFelice.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{
namespace dragModels
{
    defineTypeNameAndDebug(DiFelice, 0);
    addToRunTimeSelectionTable(dragModel, DiFelice, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::unresolvedCoupling::dragModels::DiFelice::DiFelice
(
    const dictionary& dict,
    const scalar rho,
    const scalar nu
)
:
    dragModel(dict, rho, nu)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::unresolvedCoupling::dragModels::DiFelice::beta
(
    const scalar alpha,
    const scalar magUr,
    const scalar d
) const
{
    const scalar Re = max(alpha*magUr*d/nu_, VSMALL);
    const scalar chi =
        3.7 - 0.65*std::exp(-0.5*sqr(1.5 - std::log10(Re)));
    // C_d |u - v|, written so that it stays finite as |u - v| -> 0
    const scalar CdUr =
        sqr(0.63*std::sqrt(magUr) + 4.8*std::sqrt(nu_/(alpha*d)));
    const scalar A = constant::mathematical::pi*sqr(d)/4;
    return 0.5*CdUr*rho_*A*std::pow(alpha, 2 - chi);
}

// ************************************************************************* //
