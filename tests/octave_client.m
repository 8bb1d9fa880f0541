% The Octave client test (tests/octave.sh writes the files): jp-lin's
% point file loads with one run line and gives a system; damp agrees with
% jp-lin's modal table; the rigid body is controllable; an LQR design on it
% is stable; step responds on every output; the CSV files of jp-trim,
% jp-sweep and jp-sim load with dlmread, blanks as NaN.
% Prints 'octave: N passed, M failed' and exits 1 if any failed.
pkg load control
npass = 0; nfail = 0;
function [np, nf] = check(np, nf, cond, what)
  if cond
    np = np + 1;
  else
    nf = nf + 1;
    fprintf(2, 'FAIL: %s\n', what);
  end
end
% damp of a system against jp-lin's modal table (re, im, damping, wn)
function [np, nf] = damp_agrees(np, nf, sys, ref, label)
  [Wn, zeta, P] = damp(sys);
  for k = 1:rows(ref)
    lam = ref(k, 1) + 1i * ref(k, 2);
    [dist, j] = min(abs(P - lam));
    if ref(k, 1) == 0 && ref(k, 2) == 0
      % jp-lin reports roots below its finite-difference noise (1e-7) as 0
      [np, nf] = check(np, nf, abs(P(j)) < 1e-7, sprintf('%sneutral root %g', label, abs(P(j))));
    else
      tol = 1e-10 * max(1, abs(lam));
      [np, nf] = check(np, nf, dist <= tol, sprintf('%sroot %g%+gi: nearest %g%+gi', label, real(lam), imag(lam), real(P(j)), imag(P(j))));
      [np, nf] = check(np, nf, abs(Wn(j) - ref(k, 4)) <= tol, sprintf('%swn %g against %g', label, Wn(j), ref(k, 4)));
      [np, nf] = check(np, nf, abs(zeta(j) - ref(k, 3)) <= 1e-10, sprintf('%sdamping %g against %g', label, zeta(j), ref(k, 3)));
    end
  end
end
d = getenv('JP_OCTAVE_DIR');
run(fullfile(d, 'lin', 'V10.m'));
[npass, nfail] = check(npass, nfail, exist('sys') == 1 && exist('sys_rigid') == 1, 'the .m defines sys and sys_rigid');
[npass, nfail] = check(npass, nfail, numel(xtrim) == size(A, 1) && numel(utrim) == size(B, 2), 'xtrim, utrim sizes');
% jp-lin's modes: re, im, damping, wn (one row per real root or pair)
[npass, nfail] = damp_agrees(npass, nfail, sys_rigid, dlmread(fullfile(d, 'modes.txt')), '');
n = numel(rigid);
[npass, nfail] = check(npass, nfail, rank(ctrb(sys_rigid)) == n, sprintf('rank(ctrb) %d of %d', rank(ctrb(sys_rigid)), n));
[K, S, e] = lqr(sys_rigid, eye(n), eye(numel(rigid_inputs)));
cl = eig(A(rigid, rigid) - B(rigid, rigid_inputs) * K);
[npass, nfail] = check(npass, nfail, all(real(cl) < 0), sprintf('LQR closed loop: largest real part %g', max(real(cl))));
[y, t] = step(sys, 1);
[npass, nfail] = check(npass, nfail, size(y, 2) == numel(outputs) && size(y, 3) == numel(inputs) && all(isfinite(y(:))), 'step responses for every output and input');
% the closed loop's file: xtrim has as many entries as A has states
run(fullfile(d, 'cl', 'V10.m'));
[npass, nfail] = check(npass, nfail, numel(xtrim) == size(A, 1) && numel(states) == size(A, 1), 'closed loop xtrim');
[npass, nfail] = check(npass, nfail, all(real(eig(sys_rigid)) < 0), 'the attitude loop is stable at 10 m/s');
% the quad (tests/octave.sh): 16 states with an engine power each, its
% own four controls, the rigid body of 8 states and 4 engines; damp
% agrees with jp-lin's modes there too
run(fullfile(d, 'quad', 'V0.m'));
[npass, nfail] = check(npass, nfail, all(size(A) == [16 16]) && all(size(B) == [16 4]) && numel(states) == 16, 'quad: A 16 x 16, B 16 x 4');
[npass, nfail] = check(npass, nfail, strcmp(states{13}, 'Pe_m_fr [W]') && strcmp(states{16}, 'Pe_m_rr [W]'), 'quad: engine states by name');
[npass, nfail] = check(npass, nfail, isequal(inputs, {'thr [-]', 'droll [-]', 'dpitch [-]', 'dyaw [-]'}), 'quad: controls by name');
[npass, nfail] = check(npass, nfail, numel(rigid) == 12 && isequal(rigid_inputs, [2 3 4 1]), 'quad: rigid body and its inputs by axis (roll, pitch, yaw, climb)');
[npass, nfail] = damp_agrees(npass, nfail, sys_rigid, dlmread(fullfile(d, 'quad_modes.txt')), 'quad: ');
% controllable (the Hautus test, one root at a time: the Kalman matrix of
% this system spans 20 decades, from the 0.05 s motor lags to the slow
% rigid roots, and its numerical rank means nothing)
Ar = A(rigid, rigid); Br = B(rigid, rigid_inputs); ev = eig(Ar); pbh = 12;
for k = 1:numel(ev)
  pbh = min(pbh, rank([Ar - ev(k) * eye(12), Br]));
end
[npass, nfail] = check(npass, nfail, pbh == 12, sprintf('quad: Hautus rank %d of 12', pbh));
% CSV: a header row, then numbers; blanks are NaN (text columns read as 0)
T = dlmread(fullfile(d, 'trim.csv'), ',', 1, 0);
[npass, nfail] = check(npass, nfail, rows(T) == 31 && T(1, 1) == 0 && T(31, 1) == 30, 'trim CSV rows');
[npass, nfail] = check(npass, nfail, isnan(T(31, 2)) && isfinite(T(1, 2)), 'a failed trim reads as NaN, a trimmed one as a number');
S = dlmread(fullfile(d, 'sweep', 'summary.csv'), ',', 1, 0);
[npass, nfail] = check(npass, nfail, rows(S) == 3 && all(S(:, 2) == [0.03; 0.06; 0.09]), 'sweep summary rows and grid values');
H = dlmread(fullfile(d, 'sim.csv'), ',', 1, 0);
[npass, nfail] = check(npass, nfail, rows(H) == 101 && abs(H(end, 1) - 1) < 1e-12 && all(isfinite(H(:))), 'simulation history');
printf('octave: %d passed, %d failed\n', npass, nfail);
exit(nfail > 0);
