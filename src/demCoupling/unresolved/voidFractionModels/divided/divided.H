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
    Foam::unresolvedCoupling::voidFractionModels::divided

Description
    Void fraction model: the particle is divided into sub-volumes. The points
    o = ((i + 1/2) h - 1, (j + 1/2) h - 1, (k + 1/2) h - 1), h = 2/m,
    i, j, k = 0 .. m-1, of a cubic lattice over the bounding cube of the unit
    ball are kept where |o| < 1, each with the same weight 1/K (K kept
    points). The set is symmetric about the centre (its centroid is the
    particle centre) and for m = 4 has K = 32 points. Cells cut by the
    particle receive their share, so the void fraction varies smoothly as
    a particle crosses a face.

    \verbatim
        voidFraction    divided;
        dividedCoeffs   { divisions 4; }   // m, 2 .. 10 (optional)
    \endverbatim

SourceFiles
    divided.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_voidFractionModels_divided_H
#define unresolvedCoupling_voidFractionModels_divided_H

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{
namespace voidFractionModels
{

/*---------------------------------------------------------------------------*\
                           Class divided Declaration
\*---------------------------------------------------------------------------*/

class divided
:
    public voidFractionModel
{
public:

    //- Runtime type information
    TypeName("divided");


    // Constructors

        //- Construct from the model's dictionary
        explicit divided(const dictionary& dict);


    //- Destructor
    virtual ~divided() = default;


    // Member Functions

        //- dividedCoeffs: divisions
        virtual wordList coeffsKeywords() const
        {
            return wordList({"divisions"});
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace voidFractionModels
} // End namespace unresolvedCoupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
