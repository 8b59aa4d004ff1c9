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
    Foam::unresolvedCoupling::particleForces::pressureGradient

Description
    The pressure-gradient force on a particle, F = -rho V_p grad(p), with the
    kinematic pressure p of the incompressible solver (no hydrostatic part:
    buoyancy is the \c archimedes force).

SourceFiles
    pressureGradient.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_particleForces_pressureGradient_H
#define unresolvedCoupling_particleForces_pressureGradient_H

#include "particleForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{
namespace particleForces
{

/*---------------------------------------------------------------------------*\
                           Class pressureGradient Declaration
\*---------------------------------------------------------------------------*/

class pressureGradient
:
    public particleForce
{
public:

    //- Runtime type information
    TypeName("pressureGradient");


    // Constructors

        //- Construct from the coefficients, the density and gravity
        pressureGradient(const dictionary& dict, const scalar rho, const vector& g);


    //- Destructor
    virtual ~pressureGradient() = default;


    // Member Functions

        //- Force [N]
        virtual vector force(const fluidAtParticle& f, const scalar Vp) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleForces
} // End namespace unresolvedCoupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
