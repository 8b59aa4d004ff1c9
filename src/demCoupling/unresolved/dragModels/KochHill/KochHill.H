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

Class
    Foam::unresolvedCoupling::dragModels::KochHill

Description
    Koch and Hill drag (Hill, Koch and Ladd 2001, J. Fluid Mech. 448; the
    form of Benyahia, Syamlal and O'Brien 2006, Powder Technol. 167), for
    solid fraction phi = 1 - alpha:
    \f[
        \beta = 3 \pi \mu d \alpha^2 \left(F_0 + \frac{1}{2} F_3 Re\right)
    \f]
    \f[
        F_0 = \frac{1 + 3\sqrt{\phi/2} + \frac{135}{64}\phi\ln\phi
          + 16.14\phi}{1 + 0.681\phi - 8.48\phi^2 + 8.16\phi^3}
        \;(\phi < 0.4), \quad
        F_0 = \frac{10\phi}{\alpha^3} \;(\phi \ge 0.4), \quad
        F_3 = 0.0673 + 0.212\phi + \frac{0.0232}{\alpha^5}
    \f]
    with Re = alpha |u - v| d / nu. At phi -> 0, beta -> 3 pi mu d
    (1 + 0.045 Re): Stokes drag, with a weaker inertial correction than
    Schiller-Naumann's (the law was fitted for Re < ~100 in arrays).

    \verbatim
        drag    KochHill;
    \endverbatim

SourceFiles
    KochHill.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_dragModels_KochHill_H
#define unresolvedCoupling_dragModels_KochHill_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class KochHill Declaration
\*---------------------------------------------------------------------------*/

class KochHill
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("KochHill");


    // Constructors

        //- Construct from the model's dictionary and the fluid properties
        KochHill(const dictionary& dict, const scalar rho, const scalar nu);


    //- Destructor
    virtual ~KochHill() = default;


    // Member Functions

        //- Drag coefficient [kg/s]
        virtual scalar beta
        (
            const scalar alpha,
            const scalar magUr,
            const scalar d
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace unresolvedCoupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
