% jp-design's JSON against Octave's control package (tests/design_app.sh
% writes the files; JP_DESIGN_FILES lists them, JP_DESIGN_MARGINS those
% whose margins are checked, both ':'-separated; a design with the climb
% rate's integral is checked on its augmented A, B as any other):
%  - K equals Octave's lqr on the file's own A, B, Q, R to 1e-8 relative:
%    the problem given to lqr in the units of the design's ranges
%    (x = S xs, u = T us, S and T the diagonal of state_ranges and
%    input_ranges: lqr(S\A*S, S\B*T, S*Q*S, T*R*T), K = T Ks S^-1, the same
%    problem), each row of K in those units (K(i,j) * range_j / range_i)
%    against the row's largest gain (the Pe column, per W, and the angle
%    columns then compare; entries that are rounding noise, 1e-14 of their
%    row, have no relative digits to match).  Octave's lqr on the raw A, B,
%    Q, R (Pe in W beside angles in rad) leaves residuals of the Riccati
%    equation of up to 1e-5 of its terms (the quad; p11 at 16 m/s), and its
%    K is off by as much; in ranges its residuals are 1e-13, as jp-design's
%    are in either form;
%  - the Riccati residual of the file's X in the ranges' units,
%    S (A'X + XA - X B R^-1 B' X + Q) S, is at most 1e-10 of its terms;
%  - the closed-loop eigenvalues equal eig(A - B*K) to 1e-8 relative, each
%    matched to its nearest, one to one;
%  - the margins of every channel of every point of the margins file equal
%    margin() of the broken loop ss(A - B K + b_i K_i, b_i, K_i, 0): the
%    phase margin and its frequency to 1e-6, the gain margin where margin()
%    reports one (it looks at w > 0 only: the nearest upward crossing, or
%    else the nearest downward one), and a downward margin at w = 0 equals
%    dcgain's -20 log10 |L(0)| with L(0) < 0.
% Prints 'design-octave: N passed, M failed' and exits 1 if any failed.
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
function v = num(x, default)
  if isempty(x)
    v = default;   % null: no crossing
  else
    v = x;
  end
end
files = strsplit(getenv('JP_DESIGN_FILES'), ':');
for f = 1:numel(files)
  d = jsondecode(fileread(files{f}));
  S = diag(d.state_ranges); T = diag(d.input_ranges);
  P = d.points;
  if iscell(P), P = [P{:}]; end
  for k = 1:numel(P)
    p = P(k);
    if ~strcmp(p.status, 'ok'), continue; end
    lab = sprintf('%s %g m/s', files{f}, p.airspeed_mps);
    A = p.A; B = p.B; Q = p.Q; R = p.R; K = p.K;
    [npass, nfail] = check(npass, nfail, isequal(size(K), [columns(B), rows(A)]), [lab ': K''s shape']);
    Kos = lqr(S \ A * S, S \ B * T, S * Q * S, T * R * T);
    Ks = T \ K * S;
    rel = max(max(abs(Ks - Kos), [], 2) ./ max(abs(Kos), [], 2));
    [npass, nfail] = check(npass, nfail, rel <= 1e-8, sprintf('%s: K against lqr: %.3g relative', lab, rel));
    X = p.X;
    res = max(max(abs(S * (A' * X + X * A - X * B * (R \ B') * X + Q) * S)));
    terms = max(max(abs(S * (A' * X) * S))) + max(max(abs(S * Q * S)));
    [npass, nfail] = check(npass, nfail, res <= 1e-10 * terms, sprintf('%s: Riccati residual %.3g of terms %.3g', lab, res, terms));
    e = complex([p.eigenvalues.re], [p.eigenvalues.im]).';
    eo = eig(A - B * K);
    worst = 0;
    for j = 1:numel(e)
      [dist, i] = min(abs(eo - e(j)));
      worst = max(worst, dist / abs(eo(i)));
      eo(i) = Inf;
    end
    [npass, nfail] = check(npass, nfail, worst <= 1e-8 && numel(e) == rows(A), sprintf('%s: eigenvalues against eig(A - B K): %.3g relative', lab, worst));
    [npass, nfail] = check(npass, nfail, max([p.eigenvalues.re]) < 0, sprintf('%s: closed loop not stable', lab));
    if ~any(strcmp(files{f}, strsplit(getenv('JP_DESIGN_MARGINS'), ':'))), continue; end
    for i = 1:columns(B)
      m = p.margins(i);
      Ai = A - B * K + B(:, i) * K(i, :);
      L = ss(Ai, B(:, i), K(i, :), 0);
      [gm, pm, wgm, wpm] = margin(L);
      ml = sprintf('%s %s', lab, m.input);
      % margin's phase margin is 180 + arg L at the crossover, in (0, 360]:
      % the lag or lead to -1 is the lesser of it and 360 minus it
      [npass, nfail] = check(npass, nfail, abs(min(pm, 360 - pm) - num(m.pm_deg, Inf)) <= 1e-6 * abs(pm) ...
                             && abs(wpm - num(m.pm_radps, NaN)) <= 1e-6 * wpm, ...
                             sprintf('%s: phase margin %.10g at %.10g against margin''s %.10g at %.10g', ml, num(m.pm_deg, Inf), num(m.pm_radps, NaN), pm, wpm));
      up = num(m.gm_up_db, Inf); wup = num(m.gm_up_radps, NaN);
      dn = num(m.gm_down_db, -Inf); wdn = num(m.gm_down_radps, NaN);
      if isfinite(up) && wup > 0
        mine = up; wmine = wup;
      elseif isfinite(dn) && wdn > 0
        mine = dn; wmine = wdn;
      else
        mine = Inf; wmine = NaN;
      end
      if isinf(mine)
        [npass, nfail] = check(npass, nfail, isinf(gm), sprintf('%s: no gain margin at w > 0, margin has %.10g dB at %g', ml, 20 * log10(gm), wgm));
      else
        [npass, nfail] = check(npass, nfail, abs(20 * log10(gm) - mine) <= 1e-6 * abs(mine) && abs(wgm - wmine) <= 1e-6 * wmine, ...
                               sprintf('%s: gain margin %.10g dB at %.10g against margin''s %.10g at %.10g', ml, mine, wmine, 20 * log10(gm), wgm));
      end
      if isfinite(dn) && wdn == 0
        g0 = dcgain(L);
        [npass, nfail] = check(npass, nfail, g0 < 0 && abs(-20 * log10(abs(g0)) - dn) <= 1e-8 * abs(dn), sprintf('%s: the margin at w = 0, %.10g dB, against dcgain %.10g', ml, dn, g0));
      end
    end
  end
end
printf('design-octave: %d passed, %d failed\n', npass, nfail);
exit(nfail > 0);
