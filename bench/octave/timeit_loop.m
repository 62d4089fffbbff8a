% r = timeit_loop(f): seconds per call of f, calling it until at least 1 s has passed (as Google
% Benchmark's --benchmark_min_time=1 does on the microrov side). Shared by the side-by-side scripts.
function r = timeit_loop(f)
  n = 0; t0 = tic;
  do
    f(); n++;
  until toc(t0) > 1.0
  r = toc(t0) / n;
end
