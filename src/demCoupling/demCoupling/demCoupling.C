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

#include "demCoupling.H"
#include "checkKeywords.H"
#include "Time.H"
#include "OSspecific.H"
#include "boundBox.H"
#include "unitConversion.H"
#include "Tuple2.H"
#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace Foam
{

//- The dictionary's IOobject; READ_IF_PRESENT semantics without the
//  warning: absent means no coupling
static IOobject demCouplingIO(const fvMesh& mesh)
{
    IOobject io
    (
        "demCouplingProperties",
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );

    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        io.readOpt() = IOobject::NO_READ;
    }

    return io;
}


//- A path of the dictionary: expanded, and relative to the case
static fileName casePath(const fvMesh& mesh, const dictionary& dict, const word& key)
{
    fileName f(dict.get<fileName>(key));
    f.expand();

    if (!f.isAbsolute())
    {
        f = mesh.time().globalPath()/f;
    }

    return f;
}

} // End namespace Foam


Foam::scalar Foam::demCoupling::seconds(const clock::time_point& t0)
{
    return std::chrono::duration<double>(clock::now() - t0).count();
}


void Foam::demCoupling::createDem()
{
    clamfoam::DemBridgeSettings s;
    s.case_file = casePath(mesh_, dict_, "demCase");
    if (dict_.found("clamModel"))
    {
        s.model_dir = casePath(mesh_, dict_, "clamModel");
    }

    // Placement: x = R x_model + position; R is the product of rotations
    // (axis, angle in degrees) applied in the order listed
    const dictionary& place = dict_.optionalSubDict("placement");
    if (dict_.found("placement"))
    {
        checkKeywords(place, {"position", "rotations"});
    }
    const vector position(place.getOrDefault<vector>("position", Zero));
    const List<Tuple2<vector, scalar>> rotations
    (
        place.getOrDefault<List<Tuple2<vector, scalar>>>
        (
            "rotations",
            List<Tuple2<vector, scalar>>()
        )
    );

    tensor R(I);
    for (const Tuple2<vector, scalar>& rot : rotations)
    {
        vector axis(rot.first());
        const scalar angle = degToRad(rot.second());

        if (mag(axis) < SMALL)
        {
            FatalIOErrorInFunction(dict_)
                << "placement: a rotation axis must not be zero"
                << exit(FatalIOError);
        }
        axis /= mag(axis);

        // Rodrigues: R = cos(a) I + sin(a) [axis]x + (1 - cos(a)) axis axis
        const tensor K
        (
            0, -axis.z(), axis.y(),
            axis.z(), 0, -axis.x(),
            -axis.y(), axis.x(), 0
        );
        R =
        (
            std::cos(angle)*I + std::sin(angle)*K
          + (1 - std::cos(angle))*sqr(axis)
        ) & R;
    }

    for (direction k = 0; k < tensor::nComponents; ++k)
    {
        s.rotation[k] = R[k];
    }
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        s.position[k] = position[k];
    }

    // Holder
    dictionary holderNone;
    holderNone.add("type", word("none"));
    const dictionary& holder =
        dict_.found("holder") ? dict_.subDict("holder") : holderNone;
    checkKeywords(holder, {"type", "box", "wall"});
    s.holder_type = holder.get<word>("type");

    if (s.holder_type == "none")
    {}
    else if (s.holder_type == "fixedParticles")
    {
        if (holder.found("box"))
        {
            const boundBox box(holder.get<boundBox>("box"));
            s.holder_box_given = true;
            for (direction k = 0; k < vector::nComponents; ++k)
            {
                s.holder_box_min[k] = box.min()[k];
                s.holder_box_max[k] = box.max()[k];
            }
        }
    }
    else if (s.holder_type == "wall")
    {
        s.holder_wall = holder.get<word>("wall");
    }
    else
    {
        FatalIOErrorInFunction(holder)
            << "Unknown holder type " << s.holder_type << nl << nl
            << "Valid holder types :" << nl
            << "3(fixedParticles wall none)" << nl
            << exit(FatalIOError);
    }

    // demStart is used only when a run starts after 0 without a DEM
    // checkpoint; a wrong value is refused at every start
    {
        const word start(dict_.getOrDefault<word>("demStart", "checkpoint"));
        if (start != "checkpoint" && start != "initial")
        {
            FatalIOErrorInFunction(dict_)
                << "Unknown demStart " << start << nl << nl
                << "Valid demStart :" << nl << "2(checkpoint initial)" << nl
                << exit(FatalIOError);
        }
    }

    // One thread per rank in parallel (the DEM is replicated on each)
    s.threads = dict_.getOrDefault<label>("demThreads", 0);
    if (s.threads < 0)
    {
        FatalIOErrorInFunction(dict_)
            << "demThreads " << s.threads << " is outside the accepted range"
            << " [0, inf) (0: OpenMP's default on one rank, 1 per rank in"
            << " parallel)" << exit(FatalIOError);
    }
    if (s.threads == 0 && Pstream::parRun())
    {
        s.threads = 1;
    }

    Info<< "demCoupling: DEM case " << s.case_file << nl
        << "    clam model "
        << (s.model_dir.empty() ? std::string("(none)") : s.model_dir)
        << nl
        << "    placement: position " << position << " m, rotations "
        << flatOutput(rotations) << " (axis, deg)" << endl;

    try
    {
        dem_.reset(new clamfoam::DemBridge(s));
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict_)
            << e.what() << exit(FatalIOError);
    }

    Info<< dem_->describe().c_str() << endl;
}


void Foam::demCoupling::restartDem()
{
    const Time& runTime = mesh_.time();
    const fileName checkpoint
    (
        demDir_/"checkpoints"/(runTime.timeName() + ".bin")
    );

    bool resume = false;

    // A checkpoint of step 0 is the state a start wrote before the DEM's
    // first step: it holds nothing the case files do not, and edits of them
    // since (a particle moved, the holder or placement changed) must take
    // effect, so the DEM starts from them again
    bool initialState = false;
    if (isFile(checkpoint))
    {
        try
        {
            initialState = clamfoam::DemBridge::checkpoint_step(checkpoint) == 0;
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << e.what() << exit(FatalError);
        }
    }

    if (initialState)
    {
        Info<< "demCoupling: " << checkpoint << " is the DEM's initial state"
            << " (step 0): the DEM starts again from its case files" << endl;
    }
    else if (isFile(checkpoint))
    {
        try
        {
            // Every rank holds the whole DEM; one of them names the
            // parameters that differ from the checkpoint's
            dem_->read_checkpoint(checkpoint, Pstream::master());
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << e.what() << exit(FatalError);
        }
        resume = true;
        Info<< "demCoupling: restart: DEM continues from " << checkpoint
            << " (DEM time " << dem_->time() << " s, step "
            << dem_->step_index() << ")" << endl;
    }
    else if (runTime.value() > 0)
    {
        const fileNameList others
        (
            readDir(demDir_/"checkpoints", fileName::FILE)
        );
        if (others.size())
        {
            FatalErrorInFunction
                << "Restart at time " << runTime.timeName()
                << " but there is no DEM checkpoint " << checkpoint << nl
                << "Checkpoints in " << demDir_/"checkpoints" << ": "
                << others << nl
                << "Start from one of their times (startFrom startTime;"
                << " startTime ...; in system/controlDict)"
                << exit(FatalError);
        }
        // No checkpoint at all: the DEM state was lost (dem/ removed), or
        // the coupling starts on a developed flow; only the second is
        // meant, and then the dictionary says so
        const word start(dict_.getOrDefault<word>("demStart", "checkpoint"));
        if (start == "checkpoint")
        {
            FatalIOErrorInFunction(dict_)
                << "Start at time " << runTime.timeName()
                << " but there is no DEM checkpoint (" << checkpoint
                << " is missing and " << demDir_/"checkpoints"
                << " holds none)" << nl
                << "To start the DEM from its initial state on this flow,"
                << " set demStart initial; (default checkpoint)"
                << exit(FatalIOError);
        }
        Info<< "demCoupling: no DEM checkpoint for start time "
            << runTime.timeName() << ": the DEM starts from its initial"
            << " state (demStart initial)" << endl;
    }

    timeOffset_ = runTime.value() - dem_->time();

    if (Pstream::master())
    {
        try
        {
            dem_->open_output(demDir_, resume, runTime.value());
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << e.what() << exit(FatalError);
        }
    }

    if (!resume)
    {
        writeDem();
    }
}


void Foam::demCoupling::openFiles()
{
    if (!Pstream::master())
    {
        return;
    }

    const Time& runTime = mesh_.time();
    const fileName dir
    (
        runTime.globalPath()/"postProcessing"/"demCoupling"
       /runTime.timeName()
    );
    mkDir(dir);

    auto open = [&](autoPtr<OFstream>& os, const word& name)
    {
        os.reset(new OFstream(dir/name));
        os->precision(12);
    };

    // The surface coupling loads a clam through its patch; the unresolved
    // one loads the case's particles, which need not be a clam or bonded.
    const bool clam = !isA<demCouplingModels::unresolved>(model_());
    open(loadsFile_, clam ? "clamLoads.dat" : "particleLoads.dat");
    open(holderFile_, "holderReaction.dat");
    const bool bonded = !dem_->bond_type_names().empty();
    if (bonded)
    {
        open(bondsFile_, "bonds.dat");
    }

    const vector c(dem_->centre(0), dem_->centre(1), dem_->centre(2));

    OFstream& L = *loadsFile_;
    if (clam)
    {
        L << "# Fluid load on the clam (patch integrals) [N], moments about"
          << " the clam centre " << c << " [N m]" << nl
          << "# forceDefect, momentDefect: conservation of the mapping to"
          << " particles, relative to sum|F_f| and sum|c_f - c||F_f|" << nl;
    }
    else
    {
        L << "# Fluid force on the particles, summed over them [N]: Fp the"
          << " pressure-gradient and buoyancy forces, Fv the drag and"
          << " viscous-stress forces; moments about " << c << " [N m]" << nl
          << "# forceDefect: the fluid's momentum loss against the drag on"
          << " the particles (two-way coupling; 0 one-way), relative to"
          << " sum|drag|; momentDefect: unused (0)" << nl;
    }
    L << "# Time\tFx\tFy\tFz\tFpx\tFpy\tFpz\tFvx\tFvy\tFvz"
      << "\tMx\tMy\tMz\tforceDefect\tmomentDefect" << endl;

    OFstream& H = *holderFile_;
    H << "# Force [N] and moment about " << c
      << " [N m] of the holder on the " << (clam ? "clam" : "particles")
      << " (zero without a holder)" << nl
      << "# Time\tFx\tFy\tFz\tMx\tMy\tMz" << endl;

    if (!bonded)
    {
        return;
    }
    OFstream& B = *bondsFile_;
    B << "# Broken bonds, and the maximum utilisation"
      << " max(sigma/sigma_c, tau/tau_c) of the intact bonds of each type"
      << " with the bond centre [m] and region where it occurs" << nl
      << "# Time\tbroken";
    for (const std::string& t : dem_->bond_type_names())
    {
        B << '\t' << t.c_str() << ":broken\t" << t.c_str() << ":maxUtil\t"
          << t.c_str() << ":x\t" << t.c_str() << ":y\t" << t.c_str()
          << ":z\t" << t.c_str() << ":region";
    }
    B << endl;
}


void Foam::demCoupling::subSteps()
{
    const scalar dt = mesh_.time().deltaTValue();
    const scalar dtDem = dem_->case_time_step();
    const scalar ratio = dt/dtDem;

    label n = 0;

    if (adjustSubSteps_)
    {
        n = max(label(1), label(std::ceil(ratio*(1 - 1e-9))));
    }
    else
    {
        n = label(std::round(ratio));
        if (n < 1 || mag(ratio - n) > 1e-6*ratio)
        {
            const label lo = max(label(1), label(std::floor(ratio)));
            FatalErrorInFunction
                << "The fluid time step deltaT = " << dt << " s is not a"
                << " whole number of DEM steps (DEM time.step = " << dtDem
                << " s; ratio " << ratio << ")." << nl
                << "    The DEM substeps each fluid step must fill it"
                << " exactly: deltaT = n x DEM step." << nl
                << "    Set deltaT in system/controlDict to a multiple of the"
                << " DEM step, e.g. " << lo*dtDem << " s or "
                << (lo + 1)*dtDem << " s (and adjustTimeStep no), or set"
                << " 'subStepping adjust;' in"
                << " constant/demCouplingProperties to let the DEM step"
                << " shrink to deltaT/n."
                << exit(FatalError);
        }
    }

    const scalar dtSub = dt/n;

    if (n != nSub_ || mag(dtSub - dtSub_) > 1e-9*dtSub)
    {
        Info<< "demCoupling: fluid deltaT " << dt << " s = " << n
            << " DEM steps of " << dtSub << " s (DEM case step " << dtDem
            << " s, allowed " << dem_->allowed_time_step() << " s)" << endl;
    }

    nSub_ = n;
    dtSub_ = dtSub;
}


void Foam::demCoupling::writeHistory()
{
    const demCouplingModel::loadSummary& L = model_->loads();
    const scalar t = mesh_.time().value();

    scalar hf[3], hm[3];
    dem_->holder_reaction(hf, hm);
    const vector holderF(hf[0], hf[1], hf[2]);
    const vector holderM(hm[0], hm[1], hm[2]);

    dem_->bond_utilisation(util_);
    const std::vector<clamfoam::BondUtilisation>& util = util_;

    const vector F(L.force());
    if (mag(F) > peakForce_)
    {
        peakForce_ = mag(F);
        peakForceTime_ = t;
    }
    for (label k = 0; k < label(util.size()); ++k)
    {
        if (util[k].utilisation > peakUtil_[k])
        {
            peakUtil_[k] = util[k].utilisation;
            peakUtilTime_[k] = t;
            peakUtilAt_[k] =
                vector
                (
                    util[k].position[0],
                    util[k].position[1],
                    util[k].position[2]
                );
        }
    }

    if (Pstream::master())
    {
        OFstream& os = *loadsFile_;
        const vector M(L.moment());
        os  << t;
        for (const vector* v : {&F, &L.pressureForce, &L.viscousForce, &M})
        {
            os  << '\t' << v->x() << '\t' << v->y() << '\t' << v->z();
        }
        os  << '\t' << L.forceDefect << '\t' << L.momentDefect << endl;

        OFstream& h = *holderFile_;
        h   << t << '\t' << holderF.x() << '\t' << holderF.y() << '\t'
            << holderF.z() << '\t' << holderM.x() << '\t' << holderM.y()
            << '\t' << holderM.z() << endl;

        if (bondsFile_.valid())
        {
            OFstream& b = *bondsFile_;
            b   << t << '\t' << label(dem_->broken_bonds());
            for (const clamfoam::BondUtilisation& u : util)
            {
                b   << '\t' << label(u.broken) << '\t' << u.utilisation
                    << '\t' << u.position[0] << '\t' << u.position[1]
                    << '\t' << u.position[2] << '\t' << u.region;
            }
            b   << endl;
        }
    }

    Info<< "demCoupling: F = " << F << " N, M = " << L.moment()
        << " N m, holder " << holderF << " N; DEM " << nSub_ << " x "
        << dtSub_ << " s, broken bonds " << label(dem_->broken_bonds());
    for (const clamfoam::BondUtilisation& u : util)
    {
        Info<< ", " << u.type.c_str() << " max util " << u.utilisation;
    }
    Info<< nl << "    mapping defect: force " << L.forceDefect
        << ", moment " << L.momentDefect << endl;
}


void Foam::demCoupling::writeDem()
{
    if (!Pstream::master())
    {
        return;
    }

    const Time& runTime = mesh_.time();

    try
    {
        if (writeDem_)
        {
            dem_->write_output(runTime.timeName(), runTime.value());
        }
        dem_->write_checkpoint
        (
            demDir_/"checkpoints"/(runTime.timeName() + ".bin")
        );
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << e.what() << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCoupling::demCoupling(const fvMesh& mesh)
:
    mesh_(mesh),
    dict_(demCouplingIO(mesh)),
    active_(false),
    dem_(),
    model_(),
    adjustSubSteps_(false),
    writeDem_(true),
    timeOffset_(0),
    nSub_(0),
    dtSub_(0),
    demDir_(mesh.time().globalPath()/"dem"),
    loadsFile_(),
    holderFile_(),
    bondsFile_(),
    peakForce_(0),
    peakForceTime_(0),
    util_(),
    peakUtil_(),
    peakUtilTime_(),
    peakUtilAt_(),
    fluidSeconds_(0),
    demSeconds_(0),
    couplingSeconds_(0),
    nSteps_(0),
    mark_(clock::now())
{
    if (dict_.readOpt() == IOobject::NO_READ)
    {
        Info<< "demCoupling: no constant/demCouplingProperties:"
            << " DEM coupling off (plain pimpleFoam)" << nl << endl;
        return;
    }

    // The coefficient dictionaries of the registered modes pass (kept for
    // a mode not selected); a misnamed one (unresolvdCoeffs) is named here,
    // not as a missing entry of the mode's defaults
    wordList valid
    ({
        "active", "demCase", "clamModel", "placement", "holder",
        "demThreads", "subStepping", "writeDem", "demStart", "mode"
    });
    for
    (
        const word& m
      : demCouplingModel::dictionaryConstructorTablePtr_->sortedToc()
    )
    {
        valid.append(m + "Coeffs");
    }
    checkKeywords(dict_, valid);
    active_ = dict_.getOrDefault<bool>("active", true);

    if (!active_)
    {
        Info<< "demCoupling: active false in constant/demCouplingProperties:"
            << " DEM coupling off (plain pimpleFoam)" << nl << endl;
        return;
    }

    const clock::time_point t0 = clock::now();

    const word policy(dict_.getOrDefault<word>("subStepping", "exact"));
    if (policy == "adjust")
    {
        adjustSubSteps_ = true;
    }
    else if (policy != "exact")
    {
        FatalIOErrorInFunction(dict_)
            << "Unknown subStepping " << policy << nl << nl
            << "Valid subStepping :" << nl << "2(exact adjust)" << nl
            << exit(FatalIOError);
    }
    writeDem_ = dict_.getOrDefault<bool>("writeDem", true);

    createDem();
    model_ = demCouplingModel::New(dict_, mesh_, *dem_);

    const label nTypes = label(dem_->bond_type_names().size());
    peakUtil_.setSize(nTypes, 0);
    peakUtilTime_.setSize(nTypes, 0);
    peakUtilAt_.setSize(nTypes, Zero);

    restartDem();

    // The checks that need the restored DEM and the fluid step, at start-up
    // rather than after the first fluid step: the patch against the DEM
    // clam, and a fixed deltaT as a whole number of DEM steps (with
    // adjustTimeStep the first step's deltaT is not known yet)
    model_->start();
    if (!mesh_.time().controlDict().getOrDefault<bool>("adjustTimeStep", false))
    {
        subSteps();
    }

    openFiles();

    Info<< "    substepping " << policy << ": each fluid step is a whole"
        << " number of DEM steps" << nl << endl;

    couplingSeconds_ += seconds(t0);
    mark_ = clock::now();
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::demCoupling::~demCoupling()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCoupling::prepare()
{
    if (!active_)
    {
        return;
    }
    const clock::time_point t0 = clock::now();
    fluidSeconds_ +=
        std::chrono::duration<double>(t0 - mark_).count();
    model_->prepare();
    mark_ = clock::now();
    couplingSeconds_ += std::chrono::duration<double>(mark_ - t0).count();
}


bool Foam::demCoupling::modelA() const
{
    return
        active_
     && isA<demCouplingModels::unresolved>(model_())
     && refCast<const demCouplingModels::unresolved>(model_()).twoWay();
}


const Foam::demCouplingModels::unresolved&
Foam::demCoupling::unresolvedModel() const
{
    if (!active_ || !isA<demCouplingModels::unresolved>(model_()))
    {
        FatalErrorInFunction
            << "The coupling mode is not unresolved"
            << abort(FatalError);
    }
    return refCast<const demCouplingModels::unresolved>(model_());
}


void Foam::demCoupling::update()
{
    if (!active_)
    {
        return;
    }

    const clock::time_point t0 = clock::now();
    fluidSeconds_ +=
        std::chrono::duration<double>(t0 - mark_).count();

    model_->setLoads();
    subSteps();

    const clock::time_point t1 = clock::now();

    try
    {
        dem_->advance(nSub_, dtSub_);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "At fluid time " << mesh_.time().timeName() << ": "
            << e.what() << exit(FatalError);
    }

    const clock::time_point t2 = clock::now();

    const scalar lag =
        mesh_.time().value() - (dem_->time() + timeOffset_);
    if (mag(lag) > 1e-6*mesh_.time().deltaTValue())
    {
        WarningInFunction
            << "DEM time " << dem_->time() << " s + offset " << timeOffset_
            << " s differs from the fluid time " << mesh_.time().value()
            << " s by " << lag << " s" << endl;
    }

    writeHistory();
    ++nSteps_;

    mark_ = clock::now();
    demSeconds_ += std::chrono::duration<double>(t2 - t1).count();
    couplingSeconds_ +=
        std::chrono::duration<double>(t1 - t0).count()
      + std::chrono::duration<double>(mark_ - t2).count();
}


void Foam::demCoupling::write()
{
    if (!active_ || !mesh_.time().writeTime())
    {
        return;
    }

    const clock::time_point t0 = clock::now();
    fluidSeconds_ += std::chrono::duration<double>(t0 - mark_).count();

    writeDem();

    mark_ = clock::now();
    couplingSeconds_ += std::chrono::duration<double>(mark_ - t0).count();

    Info<< "demCoupling: wrote the DEM at " << mesh_.time().timeName()
        << " (" << demDir_ << ")" << endl;
    report();
}


void Foam::demCoupling::report() const
{
    if (!active_)
    {
        return;
    }

    const scalar total =
        max(fluidSeconds_ + demSeconds_ + couplingSeconds_, VSMALL);

    auto pct = [&](scalar s) { return 100*s/total; };

    Info<< "demCoupling timing (wall clock, " << nSteps_ << " steps):"
        << " fluid " << fluidSeconds_ << " s (" << pct(fluidSeconds_)
        << " %), DEM " << demSeconds_ << " s (" << pct(demSeconds_)
        << " %), coupling " << couplingSeconds_ << " s ("
        << pct(couplingSeconds_) << " %)" << nl
        << "demCoupling peaks: |F| " << peakForce_ << " N at t = "
        << peakForceTime_ << " s";

    const std::vector<std::string> names = dem_->bond_type_names();
    forAll(peakUtil_, k)
    {
        Info<< "; " << names[k].c_str() << " utilisation " << peakUtil_[k]
            << " at t = " << peakUtilTime_[k] << " s, " << peakUtilAt_[k];
    }
    Info<< "; broken bonds " << label(dem_->broken_bonds()) << endl;
}


// ************************************************************************* //
