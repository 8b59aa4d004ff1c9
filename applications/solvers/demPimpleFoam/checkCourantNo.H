// A fixed time step (adjustTimeStep no) checked against maxCo of
// system/controlDict (default 1): above it, a warning (on the first such step
// and every 100th after); above 5 maxCo, a stop. pimpleFoam would go on,
// inaccurate or blowing up later, far from the cause.
if (!adjustTimeStep && CoNum > maxCo)
{
    if (CoNum > 5*maxCo)
    {
        FatalErrorInFunction
            << "Courant number " << CoNum << " with the fixed deltaT "
            << runTime.deltaTValue() << " s is above 5 x maxCo (maxCo "
            << maxCo << ", system/controlDict; adjustTimeStep no)" << nl
            << "Reduce deltaT (a whole number of DEM steps), or set"
            << " adjustTimeStep yes with subStepping adjust in"
            << " constant/demCouplingProperties (the DEM step then shrinks"
            << " to deltaT/n)"
            << exit(FatalError);
    }
    if (nCourantWarnings++ % 100 == 0)
    {
        WarningInFunction
            << "Courant number " << CoNum << " is above maxCo " << maxCo
            << " with the fixed deltaT " << runTime.deltaTValue()
            << " s (adjustTimeStep no); " << nCourantWarnings
            << " such step(s) so far" << endl;
    }
}
