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

#include "unresolved.H"
#include "checkKeywords.H"
#include "addToRunTimeSelectionTable.H"
#include "zeroGradientFvPatchFields.H"
#include "fvc.H"
#include "turbulenceModel.H"
#include "IOdictionary.H"
#include "mathematicalConstants.H"

#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace demCouplingModels
{
    defineTypeNameAndDebug(unresolved, 0);
    addToRunTimeSelectionTable(demCouplingModel, unresolved, dictionary);
}
}

namespace
{
    //- Entries per particle of the interpolated fluid: U (3), alpha,
    //  grad p (3), div tau (3), weight
    constexpr Foam::label nFluid = 11;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCouplingModels::unresolved::locate()
{
    const label n = label(r_.size());
    if (cell_.size() != n)
    {
        cell_.setSize(n, -1);
    }
    subStart_.setSize(n + 1);
    subCell_.clear();
    subWeight_.clear();

    const List<vector>& offsets = voidFraction_->offsets();
    const scalarList& weights = voidFraction_->weights();
    const label nOff = offsets.size();
    const boundBox& bb = mesh_.bounds();
    const scalarField& V = mesh_.V();

    // The cell of every sub-volume on this processor (-1: elsewhere)
    subCand_.setSize(n*nOff);
    for (label i = 0; i < n; ++i)
    {
        label* ck = subCand_.data() + nOff*i;
        const point xc(x_[3*i], x_[3*i + 1], x_[3*i + 2]);
        const scalar r = r_[i];
        if (!bb.overlaps(xc, sqr(r)))
        {
            cell_[i] = -1;
            std::fill(ck, ck + nOff, label(-1));
            continue;
        }
        label c = cell_[i] >= 0 ? search_.findCell(xc, cell_[i]) : -1;
        if (c < 0)
        {
            c = search_.findCell(xc, -1);
        }
        cell_[i] = c;
        forAll(offsets, k)
        {
            ck[k] = c;
            if (magSqr(offsets[k]) > 0 || c < 0)
            {
                ck[k] = c >= 0 ? search_.findCell(xc + r*offsets[k], c) : -1;
                if (ck[k] < 0)
                {
                    ck[k] = search_.findCell(xc + r*offsets[k], -1);
                }
            }
        }
    }

    // A point on a processor boundary lies in a cell on both sides: the
    // lowest processor that holds it keeps it, so that every sub-volume is
    // counted once (as in a serial run, where findCell picks one cell)
    if (Pstream::parRun())
    {
        subOwner_.setSize(subCand_.size());
        const label me = Pstream::myProcNo();
        forAll(subCand_, j)
        {
            subOwner_[j] = subCand_[j] >= 0 ? me : labelMax;
        }
        Pstream::listCombineGather(subOwner_, minEqOp<label>());
        Pstream::listCombineScatter(subOwner_);
        forAll(subCand_, j)
        {
            if (subOwner_[j] != me)
            {
                subCand_[j] = -1;
            }
        }
    }

    // Solid volume per cell, then the void fraction (this also stores the
    // void fraction of the previous step as the old time)
    scalarField& a = alpha_.primitiveFieldRef();
    a = 0;
    for (label i = 0; i < n; ++i)
    {
        subStart_[i] = subCell_.size();
        const scalar Vp = 4.0/3.0*constant::mathematical::pi*pow3(r_[i]);
        for (label k = 0; k < nOff; ++k)
        {
            const label ck = subCand_[nOff*i + k];
            if (ck >= 0)
            {
                subCell_.append(ck);
                subWeight_.append(weights[k]);
                a[ck] += weights[k]*Vp;
            }
        }
    }
    subStart_[n] = subCell_.size();

    nClipped_ = 0;
    forAll(a, celli)
    {
        a[celli] = 1 - a[celli]/V[celli];
        if (a[celli] < alphaMin_)
        {
            a[celli] = alphaMin_;
            ++nClipped_;
        }
    }
    alpha_.correctBoundaryConditions();
    reduce(nClipped_, sumOp<label>());
    if (nClipped_)
    {
        WarningInFunction
            << nClipped_ << " cells would have a void fraction below alphaMin "
            << alphaMin_ << " and were clipped to it: the particles are"
            << " packed denser than the model allows, or the cells are too"
            << " small for unresolved coupling" << endl;
    }
}


void Foam::demCouplingModels::unresolved::interpolate
(
    const bool withGradients
)
{
    const label n = label(r_.size());
    fluid_.setSize(nFluid*n);
    fluid_ = 0;

    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
    const scalarField& a = alpha_.primitiveField();

    tmp<volVectorField> tgradp;
    tmp<volVectorField> tdivTau;
    if (withGradients)
    {
        const volScalarField& p = mesh_.lookupObject<volScalarField>(pName_);
        tgradp = fvc::grad(p);
        if (needDivTau_)
        {
            const turbulenceModel& turbulence =
                mesh_.lookupObject<turbulenceModel>
                (
                    turbulenceModel::propertiesName
                );
            tdivTau =
                fvc::div(turbulence.nuEff()*dev(twoSymm(fvc::grad(U))));
        }
    }

    for (label i = 0; i < n; ++i)
    {
        scalar* f = fluid_.data() + nFluid*i;
        for (label s = subStart_[i]; s < subStart_[i + 1]; ++s)
        {
            const label c = subCell_[s];
            const scalar w = subWeight_[s];
            for (direction k = 0; k < vector::nComponents; ++k)
            {
                f[k] += w*U[c][k];
            }
            f[3] += w*a[c];
            if (withGradients)
            {
                for (direction k = 0; k < vector::nComponents; ++k)
                {
                    f[4 + k] += w*tgradp()[c][k];
                    if (needDivTau_)
                    {
                        f[7 + k] += w*tdivTau()[c][k];
                    }
                }
            }
            f[10] += w;
        }
    }

    // Every processor gets the same sums (only one processor holds each
    // sub-volume, so a sum with the others' zeros is exact)
    Pstream::listCombineGather(fluid_, plusEqOp<scalar>());
    Pstream::listCombineScatter(fluid_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCouplingModels::unresolved::unresolved
(
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh,
    clamfoam::DemBridge& dem
)
:
    demCouplingModel(modelType, dict, mesh, dem),
    rho_(coeffs_.get<scalar>("rho")),
    nu_(0),
    twoWay_(true),
    explicit_(false),
    alphaMin_(coeffs_.getOrDefault<scalar>("alphaMin", 0.1)),
    UName_(coeffs_.getOrDefault<word>("U", "U")),
    pName_(coeffs_.getOrDefault<word>("p", "p")),
    voidFraction_(),
    drag_(),
    forces_(),
    needDivTau_(false),
    g_(dem.gravity(0), dem.gravity(1), dem.gravity(2)),
    search_(mesh),
    alpha_
    (
        IOobject
        (
            "voidfraction",
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, scalar(1)),
        zeroGradientFvPatchScalarField::typeName
    ),
    Ksl_
    (
        IOobject
        (
            "Ksl",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("zero", inv(dimTime), Zero)
    ),
    KslUs_
    (
        IOobject
        (
            "KslUs",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector("zero", dimAcceleration, Zero)
    ),
    nOutside_(-1),
    nClipped_(0),
    history_()
{
    if (rho_ <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "rho " << rho_ << " kg/m3 must be positive"
            << exit(FatalIOError);
    }
    if (alphaMin_ <= 0 || alphaMin_ >= 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "alphaMin " << alphaMin_ << " is outside the accepted range"
            << " (0, 1)" << exit(FatalIOError);
    }

    if (dict.isDict(modelType + "Coeffs"))
    {
        checkKeywords
        (
            coeffs_,
            {
                "rho", "alphaMin", "U", "p", "coupling", "momentumCoupling",
                "voidFraction", "drag", "forces"
            },
            true
        );
    }
    const word coupling(coeffs_.getOrDefault<word>("coupling", "twoWay"));
    if (coupling == "oneWay")
    {
        twoWay_ = false;
    }
    else if (coupling != "twoWay")
    {
        FatalIOErrorInFunction(coeffs_)
            << "Unknown coupling " << coupling << nl << nl
            << "Valid coupling :" << nl << "2(twoWay oneWay)" << nl
            << exit(FatalIOError);
    }

    const word exchange
    (
        coeffs_.getOrDefault<word>("momentumCoupling", "implicit")
    );
    if (exchange == "explicit")
    {
        explicit_ = true;
    }
    else if (exchange != "implicit")
    {
        FatalIOErrorInFunction(coeffs_)
            << "Unknown momentumCoupling " << exchange << nl << nl
            << "Valid momentumCoupling :" << nl << "2(implicit explicit)" << nl
            << exit(FatalIOError);
    }

    // The fluid's viscosity: Newtonian transportProperties
    const IOdictionary& transport =
        mesh.lookupObject<IOdictionary>("transportProperties");
    const word law
    (
        transport.getOrDefault<word>("transportModel", "Newtonian")
    );
    if (law != "Newtonian")
    {
        FatalIOErrorInFunction(transport)
            << "The unresolved coupling needs a Newtonian fluid"
            << " (transportModel Newtonian), not " << law
            << exit(FatalIOError);
    }
    nu_ = dimensionedScalar("nu", dimViscosity, transport).value();

    const word vfType(coeffs_.getOrDefault<word>("voidFraction", "divided"));
    voidFraction_ = unresolvedCoupling::voidFractionModel::New
    (
        vfType,
        coeffs_.optionalSubDict(vfType + "Coeffs")
    );
    const word dragType(coeffs_.get<word>("drag"));
    drag_ = unresolvedCoupling::dragModel::New
    (
        dragType,
        coeffs_.optionalSubDict(dragType + "Coeffs"),
        rho_,
        nu_
    );
    const wordList forceTypes
    (
        coeffs_.getOrDefault<wordList>
        (
            "forces",
            wordList({"pressureGradient", "viscous", "archimedes"})
        )
    );
    forces_.setSize(forceTypes.size());
    forAll(forceTypes, k)
    {
        forces_.set
        (
            k,
            unresolvedCoupling::particleForce::New
            (
                forceTypes[k],
                coeffs_.optionalSubDict(forceTypes[k] + "Coeffs"),
                rho_,
                g_
            )
        );
        needDivTau_ = needDivTau_ || forces_[k].needsDivTau();
    }

    // The selected models' <type>Coeffs: only the keywords each reads (a
    // misspelt one would leave its default in force). The models get
    // unresolvedCoeffs itself when their dictionary is absent.
    auto checkModelCoeffs = [&](const word& type, const wordList& valid)
    {
        if (coeffs_.isDict(type + "Coeffs"))
        {
            checkKeywords(coeffs_.subDict(type + "Coeffs"), valid);
        }
    };
    checkModelCoeffs(vfType, voidFraction_->coeffsKeywords());
    checkModelCoeffs(dragType, drag_->coeffsKeywords());
    forAll(forceTypes, k)
    {
        checkModelCoeffs(forceTypes[k], forces_[k].coeffsKeywords());
    }

    // The void fraction of the start: read back on a restart (the step
    // ending at the start time used it), else from the particles now
    dem_.particle_state(x_, v_, r_);
    const bool restarted = alpha_.headerOk();
    if (!restarted)
    {
        locate();
    }
    alpha_.oldTime();

    if (Pstream::master())
    {
        const fileName dir
        (
            mesh.time().globalPath()/"postProcessing"/"demCoupling"
           /mesh.time().timeName()
        );
        mkDir(dir);
        history_.reset(new OFstream(dir/"particles.dat"));
        history_->precision(12);
        *history_
            << "# Unresolved coupling: particles in the fluid, their mean"
            << " velocity [m/s] at the start of the step, the total drag and"
            << " total fluid force on them [N], the smallest void fraction"
            << " and the relative fluid-particle momentum defect" << nl
            << "# Time\tnParticles\tvx\tvy\tvz\tFdx\tFdy\tFdz\tFx\tFy\tFz"
            << "\talphaMin\tmomentumDefect" << endl;
    }

    Info<< "    unresolved coupling (Model A): " << r_.size() << " particles;"
        << " coupling " << coupling
        << (twoWay_ ? " (" + exchange + " momentum exchange)" : std::string())
        << ", void fraction " << vfType << " ("
        << voidFraction_->offsets().size() << " sub-volumes), drag "
        << dragType << ", forces " << flatOutput(forceTypes) << nl
        << "    fluid rho " << rho_ << " kg/m3, nu " << nu_ << " m2/s,"
        << " alphaMin " << alphaMin_ << ", gravity " << g_ << " m/s2"
        << (restarted ? "; void fraction read from the start time" : "")
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCouplingModels::unresolved::prepare()
{
    dem_.particle_state(x_, v_, r_);
    locate();
    interpolate(false);

    const label n = label(r_.size());
    beta_.setSize(n);
    drag0_.resize(3*n);
    scalarField& K = Ksl_.primitiveFieldRef();
    vectorField& KU = KslUs_.primitiveFieldRef();
    K = 0;
    KU = Zero;
    const scalarField& V = mesh_.V();
    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
    for (label i = 0; i < n; ++i)
    {
        const scalar* f = fluid_.cdata() + nFluid*i;
        const scalar w = f[10];
        if (w <= 0)
        {
            beta_[i] = 0;
            drag0_[3*i] = drag0_[3*i + 1] = drag0_[3*i + 2] = 0;
            continue;
        }
        const vector vi(v_[3*i], v_[3*i + 1], v_[3*i + 2]);
        const vector Ui(vector(f[0], f[1], f[2])/w);
        beta_[i] = drag_->beta(f[3]/w, mag(Ui - vi), 2*r_[i]);
        const vector drag0(beta_[i]*(vector(f[0], f[1], f[2]) - w*vi));
        for (direction k = 0; k < vector::nComponents; ++k)
        {
            drag0_[3*i + k] = drag0[k];
        }
        if (!twoWay_)
        {
            continue;
        }
        for (label s = subStart_[i]; s < subStart_[i + 1]; ++s)
        {
            const label c = subCell_[s];
            const scalar b = subWeight_[s]*beta_[i]/(rho_*V[c]);
            if (explicit_)
            {
                KU[c] -= b*(U[c] - vi);
            }
            else
            {
                K[c] += b;
                KU[c] += b*vi;
            }
        }
    }
    Ksl_.correctBoundaryConditions();
    KslUs_.correctBoundaryConditions();
}


void Foam::demCouplingModels::unresolved::setLoads()
{
    interpolate(true);

    const label n = label(r_.size());
    force_.resize(3*n);
    const vector centre(dem_.centre(0), dem_.centre(1), dem_.centre(2));
    loads_ = loadSummary();
    vector dragSum(Zero);
    vector vSum(Zero);
    scalar dragScale = 0;
    label nOutside = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar* f = fluid_.cdata() + nFluid*i;
        const scalar w = f[10];
        vector F(Zero);
        if (w > 0)
        {
            // Drag on the part of the particle in the fluid (weight w)
            const vector vi(v_[3*i], v_[3*i + 1], v_[3*i + 2]);
            const vector drag
            (
                explicit_
              ? vector(drag0_[3*i], drag0_[3*i + 1], drag0_[3*i + 2])
              : beta_[i]*(vector(f[0], f[1], f[2]) - w*vi)
            );
            unresolvedCoupling::fluidAtParticle fp;
            fp.U = vector(f[0], f[1], f[2])/w;
            fp.alpha = f[3]/w;
            fp.gradp = vector(f[4], f[5], f[6])/w;
            fp.divTau = vector(f[7], f[8], f[9])/w;
            const scalar Vp =
                w*4.0/3.0*constant::mathematical::pi*pow3(r_[i]);
            vector Fp(Zero), Fv(drag);
            forAll(forces_, k)
            {
                const vector Fk(forces_[k].force(fp, Vp));
                if (forces_[k].needsDivTau())
                {
                    Fv += Fk;
                }
                else
                {
                    Fp += Fk;
                }
            }
            F = Fp + Fv;
            const vector arm(x_[3*i] - centre.x(), x_[3*i + 1] - centre.y(),
                x_[3*i + 2] - centre.z());
            loads_.pressureForce += Fp;
            loads_.viscousForce += Fv;
            loads_.pressureMoment += arm ^ Fp;
            loads_.viscousMoment += arm ^ Fv;
            dragSum += drag;
            dragScale += mag(drag);
            vSum += vi;
        }
        else
        {
            ++nOutside;
        }
        for (direction k = 0; k < vector::nComponents; ++k)
        {
            force_[3*i + k] = F[k];
        }
    }
    dem_.set_particle_forces(force_.data());
    loads_.mappedForce = loads_.force();
    loads_.mappedMoment = loads_.moment();

    // The momentum the fluid lost to the particles in the step just solved,
    // from the fields of its equation, against the drag the particles get
    if (twoWay_)
    {
        const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
        const vectorField loss
        (
            rho_*mesh_.V()*(Ksl_.primitiveField()*U.primitiveField()
          - KslUs_.primitiveField())
        );
        const vector fluidLoss(gSum(loss));
        loads_.forceDefect = mag(fluidLoss - dragSum)/max(dragScale, VSMALL);
    }

    if (nOutside != nOutside_)
    {
        Info<< "demCoupling: " << nOutside << " of " << n << " particles are"
            << " outside the fluid mesh (no fluid force on them)" << endl;
        nOutside_ = nOutside;
    }
    const scalar alphaMin = gMin(alpha_.primitiveField());
    const label nIn = n - nOutside;
    const vector vMean(vSum/max(nIn, label(1)));
    if (history_.valid())
    {
        OFstream& os = *history_;
        const vector F(loads_.force());
        os  << mesh_.time().value() << '\t' << nIn;
        const vector* columns[] = {&vMean, &dragSum, &F};
        for (const vector* w : columns)
        {
            os  << '\t' << w->x() << '\t' << w->y() << '\t' << w->z();
        }
        os  << '\t' << alphaMin << '\t' << loads_.forceDefect << endl;
    }
    Info<< "demCoupling: unresolved: void fraction min "
        << alphaMin << ", mean particle velocity " << vMean
        << " m/s, drag on the particles "
        << dragSum << " N, fluid-particle momentum defect "
        << loads_.forceDefect << endl;
}

// ************************************************************************* //
