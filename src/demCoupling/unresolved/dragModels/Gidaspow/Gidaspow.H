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
    Foam::unresolvedCoupling::dragModels::Gidaspow

Description
    Gidaspow (1994) drag: Ergun's equation in dense beds and Wen and Yu's
    correlation in dilute suspensions, per particle (the volumetric
    coefficient times V_p/(1 - alpha)):
    \f[
        \beta = V_p \left[\frac{150 (1 - \alpha) \mu}{\alpha d^2}
          + \frac{1.75 \rho |u - v|}{d}\right]
        \quad (\alpha \le 0.8)
    \f]
    \f[
        \beta = V_p \frac{3}{4} \frac{C_d \rho |u - v|}{d} \alpha^{-1.65},
        \quad C_d = \frac{24}{Re}(1 + 0.15 Re^{0.687}) \;(Re < 1000),
        \; 0.44 \;(Re \ge 1000) \quad (\alpha > 0.8)
    \f]
    with Re = alpha |u - v| d / nu and V_p = pi d^3/6. At alpha = 1 the
    dilute branch is the isolated sphere with the Schiller-Naumann C_d,
    beta = 1/2 C_d rho A |u - v|; in a fixed bed the dense branch gives
    Ergun's pressure drop (tests/openfoam/run_unresolved.sh checks both).

    \verbatim
        drag    Gidaspow;
    \endverbatim

SourceFiles
    Gidaspow.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_dragModels_Gidaspow_H
#define unresolvedCoupling_dragModels_Gidaspow_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class Gidaspow Declaration
\*---------------------------------------------------------------------------*/

class Gidaspow
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("Gidaspow");


    // Constructors

        //- Construct from the model's dictionary and the fluid properties
        Gidaspow(const dictionary& dict, const scalar rho, const scalar nu);


    //- Destructor
    virtual ~Gidaspow() = default;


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
