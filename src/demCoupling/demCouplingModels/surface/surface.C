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

#include "surface.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "turbulenceModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demCouplingModels
{
    defineTypeNameAndDebug(surface, 0);
    addToRunTimeSelectionTable(demCouplingModel, surface, dictionary);
}
}

static_assert
(
    sizeof(Foam::vector) == 3*sizeof(Foam::scalar),
    "the DEM bridge reads vectorFields as flat arrays of 3 scalars"
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCouplingModels::surface::surface
(
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh,
    clamfoam::DemBridge& dem
)
:
    demCouplingModel(modelType, dict, mesh, dem),
    patchi_(-1),
    rho_(coeffs_.get<scalar>("rho")),
    pRef_(coeffs_.getOrDefault<scalar>("pRef", 0)),
    pName_(coeffs_.getOrDefault<word>("p", "p")),
    UName_(coeffs_.getOrDefault<word>("U", "U")),
    nearest_()
{
    if (dict.isDict(modelType + "Coeffs"))
    {
        checkKeywords
        (
            coeffs_,
            {"rho", "pRef", "p", "U", "patch", "momentCorrection"}
        );
    }
    const word patchName(coeffs_.get<word>("patch"));
    patchi_ = mesh_.boundaryMesh().findPatchID(patchName);

    if (patchi_ < 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "No patch " << patchName << " in the mesh" << nl
            << "Valid patches : " << mesh_.boundaryMesh().names()
            << exit(FatalIOError);
    }

    if (rho_ <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "rho " << rho_ << " kg/m3 must be positive"
            << exit(FatalIOError);
    }

    if (dem_.n_surface() == 0)
    {
        FatalIOErrorInFunction(dict)
            << "mode surface needs a clam model with surface particles:"
            << " set clamModel in constant/demCouplingProperties"
            << exit(FatalIOError);
    }

    const word correction
    (
        coeffs_.getOrDefault<word>("momentCorrection", "couple")
    );
    try
    {
        dem_.set_moment_correction(correction);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(coeffs_)
            << e.what() << exit(FatalIOError);
    }

    const label nFaces =
        returnReduce(mesh_.boundary()[patchi_].size(), sumOp<label>());

    if (nFaces == 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Patch " << patchName << " has no faces (was the clam"
            << " surface meshed by snappyHexMesh?)"
            << exit(FatalIOError);
    }

    Info<< "    surface loads on patch " << patchName << " (" << nFaces
        << " faces) -> " << dem_.n_surface() << " surface particles; rho "
        << rho_ << " kg/m3, pRef " << pRef_ << " Pa, moment correction "
        << correction << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCouplingModels::surface::assignFaces()
{
    const fvPatch& patch = mesh_.boundary()[patchi_];
    if (patch.size())
    {
        dem_.assign
        (
            reinterpret_cast<const scalar*>(patch.Cf().cdata()),
            std::size_t(patch.size()),
            nearest_
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCouplingModels::surface::start()
{
    const fvPatch& patch = mesh_.boundary()[patchi_];
    const vectorField& Cf = patch.Cf();

    // The faces' nearest particles (setLoads() assigns them again, which
    // keeps this assignment until the particles move)
    assignFaces();

    // How far the faces are from their particles: a check that the patch
    // (snappyHexMesh) and the DEM clam are placed alike
    const std::vector<double> x(dem_.surface_positions());
    scalar dMax = 0, dSum = 0;
    forAll(Cf, facei)
    {
        const std::size_t i = nearest_[facei];
        const scalar d =
            mag(Cf[facei] - vector(x[3*i], x[3*i + 1], x[3*i + 2]));
        dMax = max(dMax, d);
        dSum += d;
    }
    reduce(dMax, maxOp<scalar>());
    reduce(dSum, sumOp<scalar>());
    const label n = returnReduce(patch.size(), sumOp<label>());
    Info<< "demCoupling: patch face centre to nearest surface particle"
        << " centre: mean " << dSum/max(n, 1) << " m, max " << dMax
        << " m" << endl;

    // A patch on its clam lies within about a radius of the surface
    // particles' centres (quick clam: mean 1.4 r); a mean beyond 3 radii
    // means the two are placed apart and the loads would act elsewhere
    std::vector<double> xs, vs, rs;
    dem_.particle_state(xs, vs, rs);
    scalar rMax = 0;
    for (const double r : rs)
    {
        rMax = max(rMax, r);
    }
    if (dSum/max(n, 1) > 3*rMax)
    {
        FatalErrorInFunction
            << "The clam patch " << patch.name() << " is not on the DEM"
            << " clam: its face centres lie " << dSum/max(n, 1)
            << " m (mean) from the nearest surface particle centres,"
            << " more than 3 particle radii (3 x " << rMax << " m)" << nl
            << "Check placement (position, rotations) in"
            << " constant/demCouplingProperties against the mesh's clam"
            << " surface, and clamModel" << exit(FatalError);
    }
}


void Foam::demCouplingModels::surface::setLoads()
{
    const fvPatch& patch = mesh_.boundary()[patchi_];
    const volScalarField& p = mesh_.lookupObject<volScalarField>(pName_);
    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);

    if (p.dimensions() != dimPressure/dimDensity)
    {
        FatalErrorInFunction
            << "Field " << pName_ << " has dimensions " << p.dimensions()
            << "; the surface coupling expects the kinematic pressure"
            << " (p/rho) of an incompressible solver"
            << exit(FatalError);
    }

    const turbulenceModel& turbulence =
        mesh_.lookupObject<turbulenceModel>(turbulenceModel::propertiesName);

    const vectorField& Sf = patch.Sf();
    const scalarField& magSf = patch.magSf();
    const vectorField& Cf = patch.Cf();
    const vectorField nf(Sf/magSf);

    // Face loads of the fluid on the clam [N]
    const vectorField fP((rho_*p.boundaryField()[patchi_] + pRef_)*Sf);
    const vectorField snGradU(U.boundaryField()[patchi_].snGrad());
    const vectorField fV
    (
        -rho_*turbulence.nuEff(patchi_)*magSf
       *(snGradU - nf*(nf & snGradU))
    );
    const vectorField fTotal(fP + fV);

    const vector c(dem_.centre(0), dem_.centre(1), dem_.centre(2));
    const vectorField arm(Cf - c);

    // Accumulators: per surface particle force and couple, the two load
    // scales, then the patch integrals Fp, Fv, Mp, Mv
    const label nSurf = label(dem_.n_surface());
    const label nAcc = 6*nSurf + 2 + 12;
    scalarList acc(nAcc, Zero);
    scalar* force = acc.data();
    scalar* couple = force + 3*nSurf;
    scalar* scales = couple + 3*nSurf;
    scalar* integrals = scales + 2;

    assignFaces();
    if (patch.size())
    {
        dem_.accumulate
        (
            reinterpret_cast<const scalar*>(Cf.cdata()),
            reinterpret_cast<const scalar*>(fTotal.cdata()),
            std::size_t(patch.size()),
            nearest_.data(),
            force,
            couple,
            scales
        );
    }

    const vector Fp(sum(fP));
    const vector Fv(sum(fV));
    const vector Mp(sum(arm ^ fP));
    const vector Mv(sum(arm ^ fV));
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        integrals[k] = Fp[k];
        integrals[3 + k] = Fv[k];
        integrals[6 + k] = Mp[k];
        integrals[9 + k] = Mv[k];
    }

    // Sum over processors; the scatter sends the master's sums to all, so
    // every processor applies bit-identical loads to its copy of the DEM
    Pstream::listCombineGather(acc, plusEqOp<scalar>());
    Pstream::listCombineScatter(acc);

    for (direction k = 0; k < vector::nComponents; ++k)
    {
        loads_.pressureForce[k] = integrals[k];
        loads_.viscousForce[k] = integrals[3 + k];
        loads_.pressureMoment[k] = integrals[6 + k];
        loads_.viscousMoment[k] = integrals[9 + k];
    }

    const vector F(loads_.force());
    const vector M(loads_.moment());

    clamfoam::AppliedLoad applied;
    try
    {
        applied = dem_.apply(force, couple, F.cdata(), M.cdata(), scales);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << e.what() << exit(FatalError);
    }

    for (direction k = 0; k < vector::nComponents; ++k)
    {
        loads_.mappedForce[k] = applied.force[k];
        loads_.mappedMoment[k] = applied.moment[k];
    }
    loads_.forceDefect = applied.force_defect;
    loads_.momentDefect = applied.moment_defect;
}


// ************************************************************************* //
