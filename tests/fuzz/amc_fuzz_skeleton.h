// The fixed skeleton amc_fuzz.cpp parses AMC input against, shared with the FuzzRegression tests in core_tests so
// that the regression files replay against exactly the skeleton the fuzzer used.
#pragma once

inline constexpr const char* kAmcFuzzAsf =
    ":units\n mass 1.0\n length 0.45\n angle deg\n"
    ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n position 0 0 0\n orientation 0 0 0\n"
    ":bonedata\n"
    " begin\n id 1\n name lfemur\n direction 0 -1 0\n length 7\n axis 0 0 20 XYZ\n dof rx ry rz\n end\n"
    " begin\n id 2\n name ltibia\n direction 0 -1 0\n length 7\n axis 0 0 20 XYZ\n dof rx\n end\n"
    " begin\n id 3\n name lowerback\n direction 0 1 0\n length 2\n axis 0 0 0 XYZ\n dof rx ry rz\n end\n"
    " begin\n id 4\n name stretch\n direction 1 0 0\n length 1\n axis 0 0 0 XYZ\n dof tx l\n end\n"
    ":hierarchy\n begin\n root lfemur lowerback\n lfemur ltibia\n lowerback stretch\n end\n";
