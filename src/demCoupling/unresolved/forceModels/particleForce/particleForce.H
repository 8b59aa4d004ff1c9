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
    Foam::unresolvedCoupling::particleForce

Description
    The fluid forces on a particle besides drag, in the unresolved coupling
    (demCouplingModels::unresolved): each is one runtime-selected entry of
    the list \c forces of \c unresolvedCoeffs. A force gets the fluid at the
    particle (interpolated with the void fraction weights), the particle
    volume and the fluid density, and returns a force [N].

    Forces (each in its own file):
    - \c pressureGradient: F = -rho V_p grad(p) (p kinematic);
    - \c viscous: F = rho V_p div(tau), tau = -R_eff the deviatoric stress of
      the turbulence model (kinematic);
    - \c archimedes: F = -rho V_p g. The incompressible solver's p has no
      hydrostatic part (p = p_total - rho g.x), so buoyancy is not in
      grad(p) and is added here with the DEM's gravity.
    In Model A (CFDEMcoupling's naming) the fluid carries alpha grad(p) and
    div(alpha tau) itself, so these forces have no explicit reaction on the
    fluid; drag has (see unresolved.H).

SourceFiles
    particleForce.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_particleForce_H
#define unresolvedCoupling_particleForce_H

#include "dictionary.H"
#include "wordList.H"
#include "vector.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{

//- The fluid at one particle (void-fraction weighted means over its
//  sub-volumes); kinematic units
struct fluidAtParticle
{
    //- Interstitial velocity [m/s]
    vector U = Zero;

    //- Void fraction
    scalar alpha = 1;

    //- Gradient of the kinematic pressure [m/s2]
    vector gradp = Zero;

    //- Divergence of the kinematic deviatoric stress, -div(R_eff) [m/s2]
    vector divTau = Zero;
};


/*---------------------------------------------------------------------------*\
                        Class particleForce Declaration
\*---------------------------------------------------------------------------*/

class particleForce
{
protected:

    // Protected Data

        //- Fluid density [kg/m3]
        const scalar rho_;

        //- Gravity [m/s2]
        const vector g_;


public:

    //- Runtime type information
    TypeName("particleForce");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            particleForce,
            dictionary,
            (const dictionary& dict, const scalar rho, const vector& g),
            (dict, rho, g)
        );


    // Constructors

        //- Construct from the coefficients, the density and gravity
        particleForce(const dictionary& dict, const scalar rho, const vector& g);


    // Selectors

        //- Select the force named type
        static autoPtr<particleForce> New
        (
            const word& type,
            const dictionary& dict,
            const scalar rho,
            const vector& g
        );


    //- Destructor
    virtual ~particleForce() = default;


    // Member Functions

        //- The keywords of the model's \c \<type\>Coeffs dictionary (none
        //  by default); the coupling refuses any other one there
        virtual wordList coeffsKeywords() const
        {
            return wordList();
        }

        //- Does the force need the fluid stress divergence?
        virtual bool needsDivTau() const
        {
            return false;
        }

        //- Force [N] on a particle of volume Vp [m3]
        virtual vector force(const fluidAtParticle& f, const scalar Vp) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace unresolvedCoupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
