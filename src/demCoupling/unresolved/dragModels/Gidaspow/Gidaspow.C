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

#include "Gidaspow.H"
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
    defineTypeNameAndDebug(Gidaspow, 0);
    addToRunTimeSelectionTable(dragModel, Gidaspow, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::unresolvedCoupling::dragModels::Gidaspow::Gidaspow
(
    const dictionary& dict,
    const scalar rho,
    const scalar nu
)
:
    dragModel(dict, rho, nu)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::unresolvedCoupling::dragModels::Gidaspow::beta
(
    const scalar alpha,
    const scalar magUr,
    const scalar d
) const
{
    const scalar Vp = constant::mathematical::pi*pow3(d)/6;
    if (alpha <= 0.8)
    {
        return
            Vp*(150*(1 - alpha)*rho_*nu_/(alpha*sqr(d)) + 1.75*rho_*magUr/d);
    }
    const scalar Re = alpha*magUr*d/nu_;
    // C_d |u - v|, finite as |u - v| -> 0
    const scalar CdUr =
        Re < 1000
      ? 24*nu_/(alpha*d)*(1 + 0.15*std::pow(Re, 0.687))
      : 0.44*magUr;
    return Vp*0.75*CdUr*rho_/d*std::pow(alpha, -1.65);
}

// ************************************************************************* //
