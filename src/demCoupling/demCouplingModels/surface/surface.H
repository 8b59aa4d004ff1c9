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
    Foam::demCouplingModels::surface

Description
    Surface-load coupling: the clam's outer surface is a wall patch of the
    fluid mesh. Each fluid step the face pressure force and the wall shear
    force on that patch are integrated and mapped to the surface shell
    particles of the DEM, conserving the total force and the total moment
    about the clam centre to round-off.

    Face loads (force of the fluid on the body; S_f points out of the fluid
    domain, into the clam, n_f = S_f/|S_f|):
    \f[
        F_{p,f} = (\rho p_f + p_{ref}) S_f
    \f]
    \f[
        F_{v,f} = -\rho \nu_{eff,f} |S_f| (I - n_f n_f) \cdot
            (\partial U/\partial n)_f
    \f]
    where p is the kinematic pressure of the incompressible solver (p/rho),
    \f$\nu_{eff,f}\f$ the patch effective viscosity of the turbulence model
    (with wall functions, the nut of the wall function sets the wall shear)
    and \f$(\partial U/\partial n)_f\f$ the patch normal gradient (snGrad).
    On a no-slip wall of an incompressible flow this equals, in the
    continuum, \f$ S_f \cdot \rho R_{eff} \f$ with the full deviatoric
    stress, since the tangential derivatives and the normal strain vanish
    there; only the patch values are needed. The wallShearStress and forces
    function objects take R_eff from the cell-centred gradient instead, so
    their viscous force differs discretely (in the quick clamJet case by
    about 20 % of the viscous part, itself below 1 % of the load; the
    pressure force and moment agree to 1e-9).

    Mapping (clamfoam bridge, surface_load_map.hpp): each face goes to the
    nearest surface particle; the particle receives the face force and, with
    \c momentCorrection \c couple, the transfer couple
    \f$ (c_f - x_i) \times F_f \f$ as a torque (the rigid-body equivalent
    load, exact); with \c minimumNorm the moment defect is closed by the
    smallest force correction instead. Faces are accumulated per processor
    and the per-particle sums are added over all processors before the
    mapping is finished, so every processor sets the same loads.

    The fluid sees the clam as a fixed wall (one-way coupling of loads; the
    clam is held and its motion, micrometres, is not fed back).

Usage
    In constant/demCouplingProperties:
    \verbatim
        mode        surface;
        surfaceCoeffs
        {
            patch            clam;      // the clam's wall patch
            rho              998.2;     // fluid density [kg/m3]
            pRef             0;         // added pressure [Pa] (optional)
            momentCorrection couple;    // couple | minimumNorm (optional)
            p                p;         // (optional)
            U                U;         // (optional)
        }
    \endverbatim

    \table
        Property         | Description                     | Required | Default
        patch            | name of the clam wall patch     | yes      |
        rho              | fluid density [kg/m3]           | yes      |
        pRef             | pressure added to rho p [Pa]    | no       | 0
        momentCorrection | couple or minimumNorm           | no       | couple
        p                | name of the kinematic pressure  | no       | p
        U                | name of the velocity            | no       | U
    \endtable

SourceFiles
    surface.C

\*---------------------------------------------------------------------------*/

#ifndef demCouplingModels_surface_H
#define demCouplingModels_surface_H

#include "demCouplingModel.H"
#include "labelList.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demCouplingModels
{

/*---------------------------------------------------------------------------*\
                           Class surface Declaration
\*---------------------------------------------------------------------------*/

class surface
:
    public demCouplingModel
{
    // Private Data

        //- Index of the clam patch
        label patchi_;

        //- Fluid density [kg/m3]
        scalar rho_;

        //- Pressure added to rho p [Pa]
        scalar pRef_;

        //- Name of the pressure field
        word pName_;

        //- Name of the velocity field
        word UName_;

        //- Nearest surface particle of each patch face of this processor
        std::vector<std::size_t> nearest_;


    // Private Member Functions

        //- Assign this processor's patch faces to their nearest surface
        //  particles (nearest_; unchanged while the particles stay put)
        void assignFaces();


public:

    //- Runtime type information
    TypeName("surface");


    // Constructors

        //- Construct from the coupling dictionary, the mesh and the DEM
        surface
        (
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh,
            clamfoam::DemBridge& dem
        );


    //- Destructor
    virtual ~surface() = default;


    // Member Functions

        //- Assign the patch faces to their surface particles and check
        //  that the patch lies on the DEM clam (placement)
        virtual void start();

        //- Integrate, reduce, map and set the clam patch loads
        virtual void setLoads();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demCouplingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
