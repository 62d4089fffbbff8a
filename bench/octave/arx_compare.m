% ARX [3 2 1] by Octave's control package on the data of bench/sysid_bench.cpp, timed the way
% bench/octave/lti_compare.m times (repeat until at least 1 s has passed). Octave's arx starts
% its regressors at u(t-1), so its nk = 0 is MATLAB's nk = 1.
% Usage: octave-cli -q bench/octave/arx_compare.m DATA.csv
% Prints "name,seconds_per_call" and "result,key,value" lines.
pkg load control
addpath(fileparts(mfilename("fullpath")));  % timeit_loop.m
1;

args = argv();
d = dlmread(args{1}, ',', 1, 0);   % columns t, u, y
dat = iddata(d(:, 3), d(:, 2), d(2, 1) - d(1, 1));
estimate = @() arx(dat, 'na', 3, 'nb', 2, 'nk', 0);
printf("Arx321_1e5Samples,%.9g\n", timeit_loop(estimate));
sys = estimate();
[num, den] = filtdata(sys);
a = den{1, 1}; b = num{1, 1};
printf("result,a1,%.12g\nresult,a2,%.12g\nresult,a3,%.12g\n", a(2), a(3), a(4));
printf("result,b1,%.12g\nresult,b2,%.12g\n", b(2), b(3));
