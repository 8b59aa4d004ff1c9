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
    Foam::demCouplingModel

Description
    Base class of the fluid-DEM coupling modes of demPimpleFoam: each fluid
    step, a mode turns the fluid solution into external loads on the DEM
    particles (set through clamfoam::DemBridge) and reports the totals.

    Modes are selected at run time by the keyword \c mode of
    constant/demCouplingProperties and read their \c \<mode\>Coeffs
    sub-dictionary:
    \verbatim
        mode        surface;
        surfaceCoeffs
        {
            ...
        }
    \endverbatim

    Available modes:
    - \c surface: loads on the clam's outer surface patch, mapped to the
      surface shell particles (demCouplingModels::surface);
    - \c unresolved: particles smaller than the cells, through a void
      fraction and drag laws, CFDEMcoupling's "Model A"
      (demCouplingModels::unresolved).

SourceFiles
    demCouplingModel.C
    demCouplingModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef demCouplingModel_H
#define demCouplingModel_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "dem_bridge.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class demCouplingModel Declaration
\*---------------------------------------------------------------------------*/

class demCouplingModel
{
public:

    //- The loads of one fluid step on the clam, in SI units (N, N m);
    //  moments about the clam centre
    struct loadSummary
    {
        //- Pressure force of the fluid on the clam
        vector pressureForce = Zero;

        //- Viscous (wall shear) force of the fluid on the clam
        vector viscousForce = Zero;

        //- Moment of the pressure force
        vector pressureMoment = Zero;

        //- Moment of the viscous force
        vector viscousMoment = Zero;

        //- Total force on the particles after mapping
        vector mappedForce = Zero;

        //- Total moment on the particles after mapping
        vector mappedMoment = Zero;

        //- Relative force defect of the mapping (see surface_load_map.hpp)
        scalar forceDefect = 0;

        //- Relative moment defect of the mapping
        scalar momentDefect = 0;

        //- Total fluid force
        vector force() const
        {
            return pressureForce + viscousForce;
        }

        //- Total fluid moment
        vector moment() const
        {
            return pressureMoment + viscousMoment;
        }
    };


protected:

    // Protected Data

        //- The fluid mesh
        const fvMesh& mesh_;

        //- The DEM
        clamfoam::DemBridge& dem_;

        //- The mode's coefficients (\<mode\>Coeffs)
        const dictionary coeffs_;

        //- Loads of the last step
        loadSummary loads_;


    // Protected Member Functions

        //- No copy construct
        demCouplingModel(const demCouplingModel&) = delete;

        //- No copy assignment
        void operator=(const demCouplingModel&) = delete;


public:

    //- Runtime type information
    TypeName("demCouplingModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            demCouplingModel,
            dictionary,
            (
                const word& modelType,
                const dictionary& dict,
                const fvMesh& mesh,
                clamfoam::DemBridge& dem
            ),
            (modelType, dict, mesh, dem)
        );


    // Constructors

        //- Construct from the coupling dictionary, the mesh and the DEM
        demCouplingModel
        (
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh,
            clamfoam::DemBridge& dem
        );


    // Selectors

        //- Select the mode named by \c mode in dict
        static autoPtr<demCouplingModel> New
        (
            const dictionary& dict,
            const fvMesh& mesh,
            clamfoam::DemBridge& dem
        );


    //- Destructor
    virtual ~demCouplingModel() = default;


    // Member Functions

        //- Once, when the DEM is made and restored (a restart) and before
        //  the first fluid step: the checks of the mode against the mesh
        //  and the DEM state, so that a misplaced case stops at start-up
        //  (nothing by default). Called on every processor.
        virtual void start()
        {}

        //- At the start of a fluid step, before the PIMPLE loop: what the
        //  fluid equations need of the particles (nothing by default)
        virtual void prepare()
        {}

        //- Compute the fluid loads of the current fluid state, reduce them
        //  over all processors and set them on the DEM particles
        virtual void setLoads() = 0;

        //- Loads of the last setLoads()
        const loadSummary& loads() const
        {
            return loads_;
        }

        //- The mode's coefficients
        const dictionary& coeffs() const
        {
            return coeffs_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
