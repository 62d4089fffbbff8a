% The Table 3 campaign (MPA, ITAE of the digital PI loop on eq 30 and eq 29, 30 s at 100 Hz,
% 50 agents, 50 iterations, 10 runs per axis) written in Octave with the same algorithm and
% cost as microrov's tune library. Prints "name,value" lines: the time, and each axis's best.
1;
function J = itae(A, B, C, kp, ki, horizon, dt)
  % The zoh-discretised plant (A, B, C) with a PI whose integrator is forward Euler: the loop
  % control::Pi runs.
  n = size(A, 1); x = zeros(n, 1); I = 0; J = 0;
  for k = 0:round(horizon / dt)
    y = C * x; e = 1 - y;
    if abs(y) > 1e4, J = 1e9 * (2 - k * dt / horizon); return; end
    u = kp * e + I; I = I + ki * dt * e;
    J = J + k * dt * abs(e) * dt;
    x = A * x + B * u;
  end
end
function [best_f, best_x] = mpa(f, lb, ub, N, T, seed)
  rand('seed', seed); randn('seed', seed);
  d = numel(lb); P = 0.5; FADs = 0.2; beta = 1.5;
  sigma = (gamma(1 + beta) * sin(pi * beta / 2) / (gamma((1 + beta) / 2) * beta * 2 ^ ((beta - 1) / 2))) ^ (1 / beta);
  X = lb + rand(N, d) .* (ub - lb); fit = zeros(N, 1);
  for i = 1:N, fit(i) = f(X(i, :)); end
  [best_f, b] = min(fit); best_x = X(b, :); Xold = X; fold = fit;
  for t = 0:T-1
    if t > 0
      [X, fit, best_f, best_x, Xold, fold] = remember(f, X, lb, ub, best_f, best_x, Xold, fold);
    end
    E = repmat(best_x, N, 1); CF = (1 - t / T) ^ (2 * t / T);
    RB = randn(N, d); RL = 0.05 * (sigma * randn(N, d)) ./ abs(randn(N, d)) .^ (1 / beta);
    for i = 1:N
      for j = 1:d
        R = rand();
        if t < T / 3
          X(i, j) = X(i, j) + P * R * RB(i, j) * (E(i, j) - RB(i, j) * X(i, j));
        elseif t > T / 3 && t < 2 * T / 3 && i <= N / 2
          X(i, j) = X(i, j) + P * R * RL(i, j) * (E(i, j) - RL(i, j) * X(i, j));
        elseif t > T / 3 && t < 2 * T / 3
          X(i, j) = E(i, j) + P * CF * RB(i, j) * (RB(i, j) * E(i, j) - X(i, j));
        else
          X(i, j) = E(i, j) + P * CF * RL(i, j) * (RL(i, j) * E(i, j) - X(i, j));
        end
      end
    end
    [X, fit, best_f, best_x, Xold, fold] = remember(f, X, lb, ub, best_f, best_x, Xold, fold);
    if rand() < FADs
      U = rand(N, d) < FADs;
      X = X + CF * ((lb + rand(N, d) .* (ub - lb)) .* U);
    else
      r = rand(); X = X + (FADs * (1 - r) + r) * (X(randperm(N), :) - X(randperm(N), :));
    end
  end
end
function [X, fit, best_f, best_x, Xold, fold] = remember(f, X, lb, ub, best_f, best_x, Xold, fold)
  X = min(max(X, lb), ub);
  for i = 1:size(X, 1)
    fit(i, 1) = f(X(i, :));
    if fit(i) < best_f, best_f = fit(i); best_x = X(i, :); end
  end
  keep = fold < fit; X(keep, :) = Xold(keep, :); fit(keep) = fold(keep);
  Xold = X; fold = fit;
end

pkg load control
G = tf([0.001124 0.0007853], [1 0.4956 0.1273]);   % eq 30
Gy = tf([6.653e-5 0.01068], [1 1.563 0.3512]);     % eq 29
Dh = ss(c2d(ss(G), 0.01, 'zoh')); Dy = ss(c2d(ss(Gy), 0.01, 'zoh'));  % once per axis
N = 50; T = 50; runs = str2double(getenv('MPA_RUNS')); if isnan(runs), runs = 10; end
t0 = tic;
[bh, bhx] = deal(inf, []); [by, byx] = deal(inf, []);
for s = 1:runs
  [f, x] = mpa(@(g) itae(Dh.a, Dh.b, Dh.c, g(1), g(2), 30, 0.01), [20 20], [400 400], N, T, s);
  if f < bh, bh = f; bhx = x; end
  [f, x] = mpa(@(g) itae(Dy.a, Dy.b, Dy.c, g(1), g(2), 30, 0.01), [50 50], [300 300], N, T, s);
  if f < by, by = f; byx = x; end
end
elapsed = toc(t0);
printf("runs,%d\nseconds,%.6g\n", runs, elapsed);
printf("heave,%.6f,%.6f,%.8g\nyaw,%.6f,%.6f,%.8g\n", bhx(1), bhx(2), bh, byx(1), byx(2), by);
