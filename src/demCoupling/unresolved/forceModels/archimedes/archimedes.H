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
    Foam::unresolvedCoupling::particleForces::archimedes

Description
    Buoyancy, F = -rho V_p g with the DEM case's gravity: the incompressible
    solver's kinematic p excludes the hydrostatic pressure, so grad(p) does
    not carry it.

SourceFiles
    archimedes.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_particleForces_archimedes_H
#define unresolvedCoupling_particleForces_archimedes_H

#include "particleForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{
namespace particleForces
{

/*---------------------------------------------------------------------------*\
                           Class archimedes Declaration
\*---------------------------------------------------------------------------*/

class archimedes
:
    public particleForce
{
public:

    //- Runtime type information
    TypeName("archimedes");


    // Constructors

        //- Construct from the coefficients, the density and gravity
        archimedes(const dictionary& dict, const scalar rho, const vector& g);


    //- Destructor
    virtual ~archimedes() = default;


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
