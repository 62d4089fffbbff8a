% The computations of bench/lti_bench.cpp in Octave's control package, timed the same way
% (repeat until at least 1 s has passed). Prints "name,seconds_per_call" lines, then results.
pkg load control
addpath(fileparts(mfilename("fullpath")));  % timeit_loop.m
1;
function s = step_info_octave(T)
  % MATLAB's stepinfo definitions applied to Octave's step response (Octave has no stepinfo).
  [y, t] = step(T);
  yf = dcgain(T);
  e = abs(y - yf); band = 0.02 * max(e);
  k = find(e > band, 1, 'last');
  s.settling_time = t(min(k + 1, numel(t)));
  [ym, km] = max(y); s.peak_time = t(km); s.overshoot = 100 * (ym - yf) / yf;
  s.rise_time = t(find(y >= 0.9 * yf, 1)) - t(find(y >= 0.1 * yf, 1));
end
function m = margins_only(L)
  % With no output arguments margin() draws a Bode plot; ask for the numbers only.
  [m.gm, m.pm, m.wcg, m.wcp] = margin(L);
end
function a = pi_loop_analysis(G, kp, ki)
  L = tf([kp ki], [1 0]) * G;
  T = feedback(L, 1);
  a.poles = pole(T);
  a.step = step_info_octave(T);
  [a.gm, a.pm, a.wcg, a.wcp] = margin(L);
end

G = tf([0.001124 0.0007853], [1 0.4956 0.1273]);   % eq 30
Gy = tf([6.653e-5 0.01068], [1 1.563 0.3512]);     % eq 29
G17 = tf(0.01009, [1 3.475 8.936 3.483]);          % eq 17
t = (0:99999)' * 0.01; u = 2 * (sin(0.05 * t) > 0) - 1;
G4 = G * Gy;

printf("PiLoopAnalysis_Eq30,%.9g\n", timeit_loop(@() pi_loop_analysis(G, 400, 104)));
printf("Margin_Eq30,%.9g\n", timeit_loop(@() margins_only(tf([400 104], [1 0]) * G)));
printf("Lsim_1e5Samples,%.9g\n", timeit_loop(@() lsim(G17, u, t)));
printf("C2d_FourthOrder,%.9g\n", timeit_loop(@() c2d(G4, 0.02)));

a = pi_loop_analysis(G, 400, 104);
printf("result,heave_mpa_pm_deg,%.6f\n", a.pm);
printf("result,heave_mpa_wcp,%.6f\n", a.wcp);
printf("result,heave_mpa_gm,%s\n", num2str(a.gm));
printf("result,heave_mpa_settling_time,%.4f\n", a.step.settling_time);
printf("result,heave_mpa_overshoot_pct,%.4f\n", a.step.overshoot);
b = pi_loop_analysis(Gy, 270, 68);
printf("result,yaw_mpa_pm_deg,%.6f\n", b.pm);
printf("result,yaw_mpa_wcp,%.6f\n", b.wcp);
y = lsim(G17, u, t);
printf("result,lsim_final,%.10g\n", y(end));
