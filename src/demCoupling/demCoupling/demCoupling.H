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
    Foam::demCoupling

Description
    The fluid-DEM coupling object of demPimpleFoam: one per run, configured
    by constant/demCouplingProperties.

    It owns the DEM (clamfoam::DemBridge over dem::Simulation, replicated on
    every processor) and a run-time selected coupling mode
    (demCouplingModel; \c surface for the intact clam, \c unresolved for
    particles smaller than the cells). Once per fluid time step, before the
    PIMPLE loop, prepare() lets the mode set up what the fluid equations need
    of the particles (unresolved: void fraction and drag exchange fields;
    modelA() tells the solver to use them). After the PIMPLE loop, update():
    - asks the mode for the fluid loads of the new fluid state; the mode
      sums them over all processors before mapping them to particles, so
      every processor advances the same DEM state;
    - advances the DEM from t - dt to t in n substeps: the fluid step must
      be a whole number of DEM steps, dt = n dt_DEM (\c subStepping
      \c exact: refused with a message otherwise; \c adjust: n is the
      smallest whole number with dt/n <= dt_DEM, and the DEM step becomes
      dt/n);
    - appends the load history (master only) to
      postProcessing/demCoupling/\<startTime\>/: clamLoads.dat (mode
      surface: total, pressure and viscous force and moment about the clam
      centre, mapping defects) or particleLoads.dat (mode unresolved: the
      fluid force on the particles, summed, its pressure-gradient/buoyancy
      and drag/viscous parts, the momentum defect), holderReaction.dat
      (force and moment of the holder) and, when the case has bond types,
      bonds.dat (broken bonds and the maximum utilisation of each bond type,
      with where it occurs).
    At write times write() writes (master only) the DEM as a ParaView series
    dem/particles.pvd and dem/bonds.pvd (files vtk/particles_\<time\>.vtp
    and vtk/bonds_\<time\>.vtp), dem/breaks.csv and the checkpoint
    dem/checkpoints/\<time\>.bin. A run started from a
    time with a checkpoint continues the DEM from it, except from the
    checkpoint a start wrote before the DEM's first step (step 0, e.g.
    0.bin): that is the case files' state, and the DEM is built from them
    again, so that their edits take effect when a run starts over. A
    checkpoint whose fixed particles are not those the holder selects now
    is refused. The log gets a timing breakdown (fluid, DEM, coupling).

    Without constant/demCouplingProperties, or with \c active \c false, the
    object does nothing and the solver is pimpleFoam.

Usage
    constant/demCouplingProperties:
    \verbatim
        active          true;
        demCase         "constant/dem/clam.yaml";   // relative to the case
        clamModel       "constant/clamModel";
        placement
        {
            position    (0 0 0);     // clam centre (model origin) [m]
            rotations                // model frame -> case frame, in order
            (
                ((1 0 0) 90)         // (axis angle [deg])
                ((0 1 0) 30)
            );
        }
        holder
        {
            type        fixedParticles;    // or: wall
            box         (-0.004 -0.1 -0.1) (0.004 0.1 0.1); // model frame [m]
            // wall     holder;            // type wall: its DEM wall name
        }
        subStepping     exact;       // exact | adjust
        demThreads      0;           // 0: default (1 per rank in parallel)
        mode            surface;
        surfaceCoeffs
        {
            patch       clam;
            rho         998.2;
        }
    \endverbatim

    \table
        Property    | Description                               | Required | Default
        active      | switch the coupling on                    | no  | true
        demCase     | DEM case YAML (particles: the model's)    | yes |
        clamModel   | clam model directory (particles.csv); mode surface | surface |
        placement   | position and rotations of the clam        | no  | origin, none
        holder      | fixedParticles (box or 'fixed' column), wall or none | no | none
        subStepping | exact or adjust                           | no  | exact
        demThreads  | OpenMP threads of the DEM                 | no  | 0
        mode        | coupling mode (surface, unresolved)       | yes |
        writeDem    | write the DEM VTK series at write times   | no  | true
        demStart    | at a start time > 0 without DEM checkpoints: checkpoint (stop) or initial (the DEM starts from its initial state) | no | checkpoint
    \endtable

    An unknown keyword, at the top level or in placement, holder and
    \<mode\>Coeffs, stops the run with the valid ones (checkKeywords.H);
    entries that an \c #include brings in for \c $variables are not checked.
    A restart at a time with no DEM checkpoint stops (the DEM state would
    start again from t = 0 while the fluid continues) unless demStart is
    initial, as for a coupling switched on over a developed flow. Mode
    surface stops when the clam patch's face centres lie more than 3
    particle radii (mean) from their nearest surface particles: the clam of
    the mesh and the DEM clam are then placed apart.

SourceFiles
    demCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_H
#define demCoupling_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "autoPtr.H"
#include "demCouplingModel.H"
#include "unresolved.H"
#include "dem_bridge.hpp"
#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class demCoupling Declaration
\*---------------------------------------------------------------------------*/

class demCoupling
{
    // Private Typedefs

        typedef std::chrono::steady_clock clock;


    // Private Data

        //- The fluid mesh
        const fvMesh& mesh_;

        //- constant/demCouplingProperties (empty when absent)
        IOdictionary dict_;

        //- Coupling switched on
        bool active_;

        //- The DEM, replicated on every processor
        autoPtr<clamfoam::DemBridge> dem_;

        //- The coupling mode
        autoPtr<demCouplingModel> model_;

        //- Adjust the DEM step to divide the fluid step (else refuse)
        bool adjustSubSteps_;

        //- Write the DEM VTK series at write times
        bool writeDem_;

        //- Fluid time minus DEM time at the start
        scalar timeOffset_;

        //- Substeps and DEM step of the last fluid step
        label nSub_;
        scalar dtSub_;

        //- Root of the DEM output (case/dem)
        fileName demDir_;

        //- Load history files (master only)
        autoPtr<OFstream> loadsFile_;
        autoPtr<OFstream> holderFile_;
        autoPtr<OFstream> bondsFile_;

        //- Peak fluid force magnitude [N] and its time
        scalar peakForce_;
        scalar peakForceTime_;

        //- Utilisation per bond type at the last step (sized once)
        std::vector<clamfoam::BondUtilisation> util_;

        //- Peak utilisation per bond type, its time and where
        List<scalar> peakUtil_;
        List<scalar> peakUtilTime_;
        List<vector> peakUtilAt_;

        //- Wall-clock seconds: fluid, DEM, coupling
        scalar fluidSeconds_;
        scalar demSeconds_;
        scalar couplingSeconds_;

        //- Steps coupled
        label nSteps_;

        //- Time of the last mark (end of the previous coupling call)
        clock::time_point mark_;


    // Private Member Functions

        //- Seconds since t0
        static scalar seconds(const clock::time_point& t0);

        //- Build the DEM from the dictionary
        void createDem();

        //- Continue from a checkpoint at the start time, if there is one
        void restartDem();

        //- Open the history files
        void openFiles();

        //- Substeps for the current fluid step
        void subSteps();

        //- Append one row to each history file, and log the step
        void writeHistory();

        //- Write the DEM VTK series and the checkpoint (master only)
        void writeDem();

        //- No copy construct
        demCoupling(const demCoupling&) = delete;

        //- No copy assignment
        void operator=(const demCoupling&) = delete;


public:

    // Constructors

        //- Construct from the mesh; reads constant/demCouplingProperties
        //  if present
        explicit demCoupling(const fvMesh& mesh);


    //- Destructor
    ~demCoupling();


    // Member Functions

        //- Coupling switched on
        bool active() const
        {
            return active_;
        }

        //- The DEM (valid when active)
        const clamfoam::DemBridge& dem() const
        {
            return *dem_;
        }

        //- Loads of the last step (valid when active)
        const demCouplingModel::loadSummary& loads() const
        {
            return model_->loads();
        }

        //- Start a fluid step: call once per time step before the PIMPLE
        //  loop (mode unresolved: void fraction and exchange fields of the
        //  particles now)
        void prepare();

        //- Does the fluid solve CFDEM's "Model A" equations (mode
        //  unresolved, coupling twoWay)?
        bool modelA() const;

        //- The unresolved mode (void fraction, exchange fields); a fatal
        //  error in any other mode
        const demCouplingModels::unresolved& unresolvedModel() const;

        //- Couple one fluid step: call once per time step after the PIMPLE
        //  loop. Sets the fluid loads on the DEM and advances it to the
        //  fluid time.
        void update();

        //- At write times: the DEM VTK series and checkpoint
        void write();

        //- Print the timing breakdown and the peaks
        void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
