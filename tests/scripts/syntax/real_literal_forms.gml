% real literal forms: exponent, leading or trailing dot, signs
1e3 = .5 = -.5 = 1.5E-2 = 5. = +7 = -0 = 2E2 type =
% expect: 1000.0
% expect: 0.5
% expect: -0.5
% expect: 0.015
% expect: 5.0
% expect: 7
% expect: 0
% expect: realtype
