# thermolio-analyze align: each check on hand-made clouds (acceptance rules, free space, point-to-plane
# agreement, viewpoints), and the whole pipeline on synthetic scans (an independent ray caster over boxes,
# SyntheticScans.hpp) with the pose between the sessions known: found, or refused where it cannot be. The
# pipeline tests register two ~50 k-point clouds each (~4 s an alignment): labelled slow.
thermolio_unit_test(test_clients_analyze_align
  SOURCES
    AlignmentAcceptanceTest.cpp
    FreeSpaceCheckTest.cpp
    AlignCloudTest.cpp
    SessionAlignerTest.cpp
  LINK thermolio_analyze_align
  SLOW SessionAligner.FindsTheKnownPoseBetweenTwoScansOfOneCourtyard SessionAligner.RefusesALoneWallItCannotPlaceAlongIt
       SessionAligner.RefusesScansOfTwoDifferentPlaces)
