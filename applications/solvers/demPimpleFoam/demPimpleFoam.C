/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2011-2017 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
    Modified 2026 by the clamfoam project: copied from pimpleFoam as the
    base of demPimpleFoam.
-------------------------------------------------------------------------------
License
    This file is part of OpenFOAM.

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

Application
    demPimpleFoam

Group
    grpIncompressibleSolvers

Description
    Transient solver for incompressible, turbulent flow of Newtonian fluids
    on a moving mesh, coupled to clamfoam's bonded-particle discrete element
    model (DEM).

    Derived from pimpleFoam of OpenFOAM v1912: its equations, in UEqn.H and
    pEqn.H, are pimpleFoam's unchanged, and the turbulence model is read
    from constant/turbulenceProperties in the same way. The coupling is one
    object of clamfoam's library libdemCoupling (Foam::demCoupling),
    configured by constant/demCouplingProperties:
    - once per time step, before the PIMPLE loop, it prepares what the fluid
      needs of the particles (mode \c unresolved: the void fraction and the
      drag exchange fields of the DEM state);
    - once per time step, after the PIMPLE loop, it maps the fluid loads to
      the DEM particles (mode \c surface: pressure and wall shear on the
      clam's wall patch, to its surface shell particles; mode
      \c unresolved: drag, pressure gradient, viscous and buoyancy forces
      per particle) and advances the DEM by whole substeps to the new fluid
      time;
    - at write times it writes the DEM (ParaView series and checkpoint).
    Without constant/demCouplingProperties, or with \c active \c false,
    the solver is pimpleFoam.

    With mode \c unresolved and \c coupling \c twoWay the fluid solves
    CFDEMcoupling's "Model A" equations instead (UEqnA.H, pEqnA.H): the
    void fraction alpha in continuity and momentum, -alpha grad(p), the
    stress div(alpha R_eff) and the implicit drag exchange -Ksl (U - Us).
    That branch has no MRF and no mesh motion: a case that asks for either
    is refused at start-up.

    After each step it prints the share of the run done, the wall time so far
    and an estimate of the time left (printProgress.H).

    With a fixed time step (\c adjustTimeStep \c no) the Courant number of
    each step is checked against \c maxCo of system/controlDict (default 1;
    checkCourantNo.H): above it the solver warns, above 5 maxCo it stops.

    \heading Solver details
    The solver uses the PIMPLE (merged PISO-SIMPLE) algorithm to solve the
    continuity equation:

        \f[
            \div \vec{U} = 0
        \f]

    and momentum equation:

        \f[
            \ddt{\vec{U}} + \div \left( \vec{U} \vec{U} \right) - \div \gvec{R}
          = - \grad p + \vec{S}_U
        \f]

    Where:
    \vartable
        \vec{U} | Velocity
        p       | Pressure
        \vec{R} | Stress tensor
        \vec{S}_U | Momentum source
    \endvartable

    Sub-models include:
    - turbulence modelling, i.e. laminar, RAS or LES
    - run-time selectable MRF and finite volume options, e.g. explicit porosity

    \heading Required fields
    \plaintable
        U       | Velocity [m/s]
        p       | Kinematic pressure, p/rho [m2/s2]
        \<turbulence fields\> | As required by user selection
    \endplaintable

Note
   The motion frequency of this solver can be influenced by the presence
   of "updateControl" and "updateInterval" in the dynamicMeshDict.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "CorrectPhi.H"
#include "fvOptions.H"
#include "demCoupling.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for incompressible, turbulent flow"
        " of Newtonian fluids on a moving mesh (pimpleFoam), coupled to"
        " clamfoam's DEM through constant/demCouplingProperties."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createDynamicFvMesh.H"
    #include "initContinuityErrs.H"
    #include "createDyMControls.H"
    #include "createFields.H"
    #include "createUfIfPresent.H"
    #include "CourantNo.H"
    #include "setInitialDeltaT.H"

    turbulence->validate();

    demCoupling coupling(mesh);

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    // A run with nothing to do (endTime not after the start, e.g. a restart
    // whose endTime was not raised) says so rather than end quietly
    if
    (
        runTime.endTime().value()
     <= runTime.value() + 0.5*runTime.deltaTValue()
    )
    {
        if (runTime.endTime().value() > runTime.value())
        {
            WarningInFunction
                << "endTime " << runTime.endTime().value()
                << " s is less than half a time step (deltaT "
                << runTime.deltaTValue() << " s) after the start time "
                << runTime.value() << " s: no time step to run (lower"
                << " deltaT or raise endTime in system/controlDict)" << endl;
        }
        else
        {
            WarningInFunction
                << "endTime " << runTime.endTime().value()
                << " s is not after the start time " << runTime.value()
                << " s: no time step to run (raise endTime in"
                << " system/controlDict, or the file it includes it from)"
                << endl;
        }
    }

    // The Model A equations (UEqnA.H, pEqnA.H) have no mesh motion and no
    // MRF: refuse a case that asks for either rather than ignore it
    if (coupling.modelA() && (mesh.dynamic() || MRF.active()))
    {
        FatalErrorInFunction
            << "demCoupling mode unresolved with two-way coupling solves the"
            << " Model A equations, which have no mesh motion and no MRF,"
            << " but ";
        if (mesh.dynamic())
        {
            FatalError
                << "constant/dynamicMeshDict selects the dynamic mesh "
                << mesh.type();
        }
        else
        {
            FatalError<< "constant/MRFProperties has active zones";
        }
        FatalError
            << nl << "    Use a static mesh without MRF, or one-way"
            << " coupling (unresolvedCoeffs { coupling oneWay; })"
            << exit(FatalError);
    }

    Info<< "\nStarting time loop\n" << endl;

    label nCourantWarnings = 0;

    while (runTime.run())
    {
        #include "readDyMControls.H"
        #include "CourantNo.H"
        #include "checkCourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        coupling.prepare();

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            if (pimple.firstIter() || moveMeshOuterCorrectors)
            {
                // Do any mesh changes
                mesh.controlledUpdate();

                if (mesh.changing())
                {
                    MRF.update();

                    if (correctPhi)
                    {
                        // Calculate absolute flux
                        // from the mapped surface velocity
                        phi = mesh.Sf() & Uf();

                        #include "correctPhi.H"

                        // Make the flux relative to the mesh motion
                        fvc::makeRelative(phi, U);
                    }

                    if (checkMeshCourantNo)
                    {
                        #include "meshCourantNo.H"
                    }
                }
            }

            if (coupling.modelA())
            {
                // Unresolved coupling: void fraction and particle drag
                #include "UEqnA.H"

                // --- Pressure corrector loop
                while (pimple.correct())
                {
                    #include "pEqnA.H"
                }
            }
            else
            {
                #include "UEqn.H"

                // --- Pressure corrector loop
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }

        coupling.update();

        runTime.write();
        coupling.write();

        runTime.printExecutionTime(Info);
        #include "printProgress.H"
    }

    coupling.report();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
