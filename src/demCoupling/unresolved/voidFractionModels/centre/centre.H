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
    Foam::unresolvedCoupling::voidFractionModels::centre

Description
    Void fraction model: the particle's whole volume belongs to the cell
    that contains its centre (one sub-volume, o = 0, w = 1). Exact where the
    particles are much smaller than the cells; it jumps as a centre crosses
    a face.

SourceFiles
    centre.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_voidFractionModels_centre_H
#define unresolvedCoupling_voidFractionModels_centre_H

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{
namespace voidFractionModels
{

/*---------------------------------------------------------------------------*\
                           Class centre Declaration
\*---------------------------------------------------------------------------*/

class centre
:
    public voidFractionModel
{
public:

    //- Runtime type information
    TypeName("centre");


    // Constructors

        //- Construct from the model's dictionary
        explicit centre(const dictionary& dict);


    //- Destructor
    virtual ~centre() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace voidFractionModels
} // End namespace unresolvedCoupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
