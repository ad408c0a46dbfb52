% check_eta_mex.m: the MEX function of `ppfxt codegen --lang mex` (ppfxt_eta_mex.c) called from
% GNU Octave (also valid MATLAB, apart from argv), checked against the C kernels.
%   octave-cli --norc check_eta_mex.m MEX_DIR C_EXAMPLE_OUTPUT PPFXT_EXE
% MEX_DIR           where ppfxt_eta_mex.mex was built (mkoctfile --mex ppfxt_eta_mex.c)
% C_EXAMPLE_OUTPUT  what examples/c/eta_example printed (ppfxt_eta_ubf29_exp at Sim I's funnel)
% PPFXT_EXE         the installed ppfxt command (`ppfxt eta --kernel --json`, the C++ kernels)
% Checks, each printed as "ok ..." or "FAIL ...":
%   - codes and values of the MEX equal the C example's bit for bit (the same generated code,
%     the same compiler, no -ffast-math: nothing may differ), NaN where the code is not 0,
%     including a point outside the funnel (code 1) and t < 0 (code 2);
%   - an invalid parameter (Ts = 0) gives code 2 at every point and names Ts, as in C;
%   - the vector form of the parameters and a scalar t or e1 give the same results;
%   - three other kernels equal `ppfxt eta --kernel --json` bit for bit, or both refuse the point as
%     outside the funnel (its C++ kernels are generated
%     from the same derivation with the same operations in the same order: IEEE double, the same
%     libm, no contraction into FMA on x86-64 without -march; 17 significant digits read back
%     exactly);
%   - malformed calls raise the documented error identifiers.
% Exits 1 if any check fails.
1;

addpath(fileparts(mfilename('fullpath')));  % ppfxt_check, ppfxt_same_bits, ppfxt_expect_error
args = argv();
if numel(args) != 3
  error('usage: octave-cli check_eta_mex.m MEX_DIR C_EXAMPLE_OUTPUT PPFXT_EXE');
end
addpath(args{1});
ppfxt = args{3};
failures = 0;

% The C example's output: "t e1 code z1 eta1 eta2" rows and "invalid Ts CODE NAME".
tab = [];
c_invalid_code = NaN;
c_invalid_name = '';
lines = strsplit(strtrim(fileread(args{2})), "\n");
for i = 1:numel(lines)
  l = strtrim(lines{i});
  if isempty(l) || l(1) == '#'
    continue;
  end
  parts = strsplit(l, ' ');
  if strcmp(parts{1}, 'invalid')
    c_invalid_code = str2double(parts{3});
    c_invalid_name = parts{4};
  else
    tab(end + 1, :) = str2double(parts);
  end
end
failures += ppfxt_check(tab(end, 3) == 2 && any(tab(:, 3) == 1) && any(tab(:, 3) == 0), ...
                  sprintf('the C example printed %d points with codes 0, 1 and 2', size(tab, 1)));

% Sim I's funnel and barrier, as in examples/c/eta_example.c; exp reads no a_l, b_l, a_u, b_u.
pf = struct('e0', -0.2443, 'delta_l', 0.05, 'delta_u', 0.05, 'einf_l', 0.03, 'einf_u', 0.03, ...
            'Ts', 1.2);
ubf = struct('c1', 1, 'c2', 1, 'm', 1/7, 'n', 1/7);
t = tab(:, 1)';
e1 = tab(:, 2)';
[z1, eta1, eta2, code, invalid] = ppfxt_eta_mex('ubf29', 'exp', pf, ubf, t, e1);
failures += ppfxt_check(isa(code, 'int32') && isequal(double(code), tab(:, 3)'), ...
                  sprintf('codes [%s] equal the C kernel''s', num2str(double(code))));
ok = code == 0;
failures += ppfxt_check(ppfxt_same_bits(z1(ok), tab(ok, 4)') && ppfxt_same_bits(eta1(ok), tab(ok, 5)') && ...
                  ppfxt_same_bits(eta2(ok), tab(ok, 6)'), ...
                  sprintf('z1, eta1, eta2 at the %d points inside equal the C kernel''s bit for bit', sum(ok)));
failures += ppfxt_check(all(isnan([z1(!ok), eta1(!ok), eta2(!ok)])), ...
                  'NaN where the code is not 0 (outside the funnel, t < 0)');
failures += ppfxt_check(strcmp(invalid, 't'), sprintf('the invalid input of t < 0 is named: ''%s''', invalid));
printf('     e.g. t = %g, e1 = %g: z1 = %.17g, eta1 = %.17g, eta2 = %.17g\n', t(3), e1(3), ...
       z1(3), eta1(3), eta2(3));

% The same through the vector forms, and with a scalar t.
pfv = [-0.2443, 0.05, 0.05, 0.03, 0.03, 1.2, 1, 1, 1, 1];
[z1v, eta1v, eta2v, codev] = ppfxt_eta_mex('ubf29', 'exp', pfv, [1, 1, 1/7, 1/7], t, e1);
failures += ppfxt_check(ppfxt_same_bits(z1v(ok), z1(ok)) && ppfxt_same_bits(eta1v(ok), eta1(ok)) && ...
                  ppfxt_same_bits(eta2v(ok), eta2(ok)) && isequal(codev, code), ...
                  'parameter vectors give the same results as structs');
[z1s, ~, ~, codes] = ppfxt_eta_mex('ubf29', 'exp', pf, ubf, t(3), e1');
failures += ppfxt_check(isequal(size(z1s), size(e1')) && codes(3) == code(3) && ...
                  ppfxt_same_bits(z1s(3), z1(3)), 'a scalar t is taken at every e1 (the shape of e1)');

% An invalid parameter: every point gets code 2 and the kernel names Ts, as in C.
bad = pf;
bad.Ts = 0;
[z1b, ~, ~, codeb, invalidb] = ppfxt_eta_mex('ubf29', 'exp', bad, ubf, [0.5, 1], -0.2443);
failures += ppfxt_check(all(codeb == 2) && codeb(1) == c_invalid_code && ...
                  strcmp(invalidb, c_invalid_name) && all(isnan(z1b)), ...
                  sprintf('Ts = 0: codes [%s], invalid ''%s'' (C: %d, %s)', num2str(double(codeb)), ...
                          invalidb, c_invalid_code, c_invalid_name));

% Other kernels against `ppfxt eta --kernel --json` (the C++ kernels of the installed command).
full = struct('e0', -0.2443, 'delta_l', 0.05, 'delta_u', 0.05, 'einf_l', 0.03, 'einf_u', 0.03, ...
              'Ts', 1.2, 'a_l', 1, 'b_l', 1, 'a_u', 1, 'b_u', 1);
cases = {'ubf30', '30', 'sech'; 'ppc', 'ppc', 'csch'; 'ubf29', '29', 'coth'};
points = [0.1, -0.2; 0.7, -0.02; 1.5, 0.02];
for c = 1:size(cases, 1)
  for p = 1:size(points, 1)
    cmd = sprintf(['%s eta --kernel --json --ubf %s --pf %s --t %.17g --e1 %.17g --e0 -0.2443 ' ...
                   '--delta-l 0.05 --delta-u 0.05 --einf-l 0.03 --einf-u 0.03 --Ts 1.2 ' ...
                   '--a-l 1 --b-l 1 --a-u 1 --b-u 1 --c1 1 --c2 1 --m 1/7 --n 1/7'], ...
                  ppfxt, cases{c, 2}, cases{c, 3}, points(p, 1), points(p, 2));
    [status, out] = system([cmd ' 2>&1']);
    what = sprintf('ppfxt_eta_%s_%s at t = %g, e1 = %g', cases{c, 1}, cases{c, 3}, ...
                   points(p, 1), points(p, 2));
    [a, b, d, cd] = ppfxt_eta_mex(cases{c, 1}, cases{c, 3}, full, ubf, points(p, 1), points(p, 2));
    if status == 2 && !isempty(strfind(out, 'outside the funnel'))
      % ppfxt eta refuses a point outside the funnel (exit 2): the kernel's code is 1 there.
      failures += ppfxt_check(cd == 1 && isnan(a), ...
                        sprintf('%s: outside the funnel for both (code %d)', what, cd));
    elseif status == 0
      ref = cellfun(@(k) str2double(regexp(out, ['"' k '":\s*([-+0-9.eE]+)'], 'tokens', 'once'){1}), ...
                    {'z1', 'eta1', 'eta2'});
      failures += ppfxt_check(cd == 0 && ppfxt_same_bits([a, b, d], ref), ...
                        sprintf('%s: MEX equals ppfxt eta bit for bit (z1 = %.17g)', what, a));
    else
      failures += ppfxt_check(false, sprintf('%s: ppfxt eta exit %d: %s', what, status, out));
    end
  end
end

% Malformed calls.
failures += ppfxt_expect_error('ppfxt:unknownKernel', @() ppfxt_eta_mex('ubf31', 'exp', pf, ubf, 0, 0), ...
                         'unknown UBF');
failures += ppfxt_expect_error('ppfxt:missingField', @() ppfxt_eta_mex('ubf29', 'sech', pf, ubf, 0, 0), ...
                         'sech without a_l');
failures += ppfxt_expect_error('ppfxt:unknownField', ...
                         @() ppfxt_eta_mex('ubf29', 'exp', setfield(pf, 'delta1', 1), ubf, 0, 0), ...
                         'unknown field delta1');
failures += ppfxt_expect_error('ppfxt:badParams', @() ppfxt_eta_mex('ubf29', 'exp', pfv(1:9), ubf, 0, 0), ...
                         'a pf vector of 9 values');
failures += ppfxt_expect_error('ppfxt:sizeMismatch', @() ppfxt_eta_mex('ubf29', 'exp', pf, ubf, [0, 1], [0, 1, 2]), ...
                         't and e1 of different sizes');
failures += ppfxt_expect_error('ppfxt:missingField', @() ppfxt_eta_mex('ubf29', 'exp', pf, [], 0, 0), ...
                         'ubf29 with ubf = []');
[~, ~, ~, cp] = ppfxt_eta_mex('ppc', 'exp', pf, [], 0.6, -0.05);
failures += ppfxt_check(cp == 0, 'ppc reads no barrier parameter: ubf = [] is accepted');

if failures
  printf('%d ppfxt_check(s) failed\n', failures);
  exit(1);
end
printf('all checks passed\n');
