// Progress of the run after each step: the share of [0, endTime] done, the
// wall-clock time since the solver started, and an estimate of the time left
// (the mean wall time per simulated second of this run so far, from its
// startTime, times the simulated time left), e.g.
//     Progress 12.5 % of endTime 0.01 s, elapsed 4 min 10 s, ~29 min 10 s left
{
    const scalar t0 = runTime.startTime().value();
    const scalar span = runTime.endTime().value() - t0;
    const scalar done = span > 0 ? min(max((runTime.value() - t0)/span, 0), 1) : 1;
    const scalar wall = runTime.elapsedClockTime();

    const auto duration = [](scalar s)
    {
        const long n = long(s + 0.5);
        OStringStream os;
        if (n >= 3600)
        {
            os << n/3600 << " h " << (n % 3600)/60 << " min";
        }
        else if (n >= 60)
        {
            os << n/60 << " min " << n % 60 << " s";
        }
        else
        {
            os << n << " s";
        }
        return os.str();
    };

    const scalar tEnd = runTime.endTime().value();
    const scalar whole = tEnd > 0 ? min(max(runTime.value()/tEnd, 0), 1) : 1;
    Info<< "Progress " << 0.1*std::round(1000*whole) << " % of endTime "
        << runTime.endTime().value() << " s, elapsed " << duration(wall).c_str();
    if (done > 0 && done < 1)
    {
        Info<< ", ~" << duration(wall*(1 - done)/done).c_str() << " left";
    }
    Info<< nl << endl;
}
