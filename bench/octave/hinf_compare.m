% The H-infinity norms of bench/robust_bench.cpp in Octave's control package (norm(sys, inf),
% SLICOT's AB13DD), timed the same way. Octave has no disk margin or mu: its nearest equivalent of
% the SISO disk margin is 1 / norm(S - 1/2, inf). Prints "name,seconds_per_call" lines, then results.
pkg load control
addpath(fileparts(mfilename("fullpath")));  % timeit_loop.m
1;
function a = disk_alpha(L)
  S = feedback(1, L);
  a = 1 / norm(S - 0.5, inf);
end

G = tf([0.001124 0.0007853], [1 0.4956 0.1273]);   % eq 30
Gy = tf([6.653e-5 0.01068], [1 1.563 0.3512]);     % eq 29
G17 = tf(0.01009, [1 3.475 8.936 3.483]);          % eq 17
Ch = tf([400 104], [1 0]); Cy = tf([270 68], [1 0]);
Lh = Ch * G; Ly = Cy * Gy;
Sh = ss(feedback(1, Lh));
% The vehicle's 2x2 loop: P = [G 0; G17 Gy], K = diag(Ch, Cy); output sensitivity (I + P K)^-1.
P = ss([G, tf(0); G17, Gy]); K = ss([Ch, tf(0); tf(0), Cy]);
So = feedback(ss(eye(2)), P * K);

printf("DiskMargin_PaperLoop/loop:0,%.9g\n", timeit_loop(@() disk_alpha(Lh)));
printf("DiskMargin_PaperLoop/loop:1,%.9g\n", timeit_loop(@() disk_alpha(Ly)));
printf("HinfNorm/model:0,%.9g\n", timeit_loop(@() norm(Sh, inf)));
printf("HinfNorm/model:1,%.9g\n", timeit_loop(@() norm(So, inf)));

printf("result,heave_mpa_alpha,%.8f\n", disk_alpha(Lh));
printf("result,yaw_mpa_alpha,%.8f\n", disk_alpha(Ly));
[n, f] = norm(Sh, inf); printf("result,heave_mpa_ms,%.8f\nresult,heave_mpa_ms_w,%.6f\n", n, f);
[n, f] = norm(So, inf); printf("result,vehicle_ms,%.8f\nresult,vehicle_ms_w,%.6f\n", n, f);
