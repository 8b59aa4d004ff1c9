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

#include "KochHill.H"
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
    defineTypeNameAndDebug(KochHill, 0);
    addToRunTimeSelectionTable(dragModel, KochHill, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::unresolvedCoupling::dragModels::KochHill::KochHill
(
    const dictionary& dict,
    const scalar rho,
    const scalar nu
)
:
    dragModel(dict, rho, nu)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::unresolvedCoupling::dragModels::KochHill::beta
(
    const scalar alpha,
    const scalar magUr,
    const scalar d
) const
{
    const scalar phi = max(1 - alpha, scalar(0));
    const scalar F0 =
        phi < 0.4
      ? (
            1 + 3*std::sqrt(phi/2)
          + (phi > 0 ? 135.0/64*phi*std::log(phi) : 0) + 16.14*phi
        )
       /(1 + 0.681*phi - 8.48*sqr(phi) + 8.16*pow3(phi))
      : 10*phi/pow3(alpha);
    const scalar F3 = 0.0673 + 0.212*phi + 0.0232/pow5(alpha);
    const scalar Re = alpha*magUr*d/nu_;
    return
        3*constant::mathematical::pi*rho_*nu_*d*sqr(alpha)*(F0 + 0.5*F3*Re);
}

// ************************************************************************* //
