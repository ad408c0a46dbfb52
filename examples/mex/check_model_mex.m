% check_model_mex.m: the MEX function of `ppfxt codegen --lang mex --model models/exp_ubf29.toml`
% (ppfxt_eta_model_exp_ubf29_mex.c) called from GNU Octave (also valid MATLAB, apart from argv),
% checked against the built-in kernel's MEX (ppfxt_eta_mex, the pair ubf29 x exp).
%   octave-cli --norc check_model_mex.m MODEL_MEX_DIR PAIR_MEX_DIR
% MODEL_MEX_DIR  where ppfxt_eta_model_exp_ubf29_mex.mex was built
% PAIR_MEX_DIR   where ppfxt_eta_mex.mex was built (check_eta_mex.m checks it against C)
% Checks, each printed as "ok ..." or "FAIL ...":
%   - at points inside the funnel (t = 0, before Ts, at and after Ts) the codes equal the
%     built-in's and z1, eta1, eta2 agree within kUlps units in the last place: the model's
%     expressions are derived from its file and simplified on their own, so the operations
%     differ from the built-in's (tests/symbolic/model_codegen_test.cpp bounds them by 1 ulp on
%     the accuracy test's points; the bound here leaves room for points off that set);
%   - outside the funnel (code 1) and t < 0 (code 2, naming 't') as the built-in, NaN there;
%   - a parameter vector gives the same bits as a struct;
%   - malformed calls raise the documented error identifiers.
% Exits 1 if any check fails.
1;

kUlps = 4;

addpath(fileparts(mfilename('fullpath')));  % ppfxt_check, ppfxt_same_bits, ppfxt_expect_error
args = argv();
if numel(args) != 2
  error('usage: octave-cli check_model_mex.m MODEL_MEX_DIR PAIR_MEX_DIR');
end
addpath(args{1});
addpath(args{2});
failures = 0;

% Sim I's funnel and barrier (models/exp_ubf29.toml's values; its parameters are the fields of
% ppfxt_pf_params, then those of ppfxt_ubf_params).
params = struct('e0', -0.2443, 'delta_l', 0.05, 'delta_u', 0.05, 'einf_l', 0.03, ...
                'einf_u', 0.03, 'Ts', 1.2, 'c1', 1, 'c2', 1, 'm', 1/7, 'n', 1/7);
pf = struct('e0', -0.2443, 'delta_l', 0.05, 'delta_u', 0.05, 'einf_l', 0.03, 'einf_u', 0.03, ...
            'Ts', 1.2);
ubf = struct('c1', 1, 'c2', 1, 'm', 1/7, 'n', 1/7);
% Inside the funnel: K_l(0.3) = -0.172, K_u(0.3) = -0.0905; K_l(0.6) = -0.0786, K_u(0.6) =
% -0.0113; from Ts on (-0.03, 0.03). Then one point above the funnel and one at t < 0.
t = [0, 0.3, 0.6, 0.9, 1.2, 2, 0.3, -1];
e1 = [-0.2443, -0.13, -0.045, -0.02, 0, 0.01, 0.5, 0];
[z1, eta1, eta2, code, invalid] = ppfxt_eta_model_exp_ubf29_mex(params, t, e1);
[z1b, eta1b, eta2b, codeb] = ppfxt_eta_mex('ubf29', 'exp', pf, ubf, t, e1);
failures += ppfxt_check(isa(code, 'int32') && isequal(code, codeb), ...
                  sprintf('codes [%s] equal the built-in kernel''s', num2str(double(code))));
failures += ppfxt_check(isequal(double(code), [0, 0, 0, 0, 0, 0, 1, 2]), ...
                  'six points inside, one outside (code 1), t < 0 (code 2)');
ok = code == 0;
ulps = @(a, b) max(abs(a - b) ./ eps(max(abs(a), abs(b))));
worst = max([ulps(z1(ok), z1b(ok)), ulps(eta1(ok), eta1b(ok)), ulps(eta2(ok), eta2b(ok))]);
failures += ppfxt_check(worst <= kUlps, ...
                  sprintf('z1, eta1, eta2 at the %d points inside within %d ulp of the built-in (worst %g)', ...
                          sum(ok), kUlps, worst));
failures += ppfxt_check(all(isnan([z1(!ok), eta1(!ok), eta2(!ok)])), 'NaN where the code is not 0');
failures += ppfxt_check(strcmp(invalid, 't'), sprintf('the invalid input of t < 0 is named: ''%s''', invalid));
printf('     e.g. t = %g, e1 = %g: z1 = %.17g, eta1 = %.17g, eta2 = %.17g\n', t(2), e1(2), ...
       z1(2), eta1(2), eta2(2));

% The vector form.
pv = [-0.2443, 0.05, 0.05, 0.03, 0.03, 1.2, 1, 1, 1/7, 1/7];
[z1v, eta1v, eta2v, codev] = ppfxt_eta_model_exp_ubf29_mex(pv, t, e1);
failures += ppfxt_check(ppfxt_same_bits(z1v(ok), z1(ok)) && ppfxt_same_bits(eta1v(ok), eta1(ok)) && ...
                  ppfxt_same_bits(eta2v(ok), eta2(ok)) && isequal(codev, code), ...
                  'a parameter vector gives the same results as the struct');

% Malformed calls.
missing = rmfield(params, 'Ts');
failures += ppfxt_expect_error('ppfxt:missingField', @() ppfxt_eta_model_exp_ubf29_mex(missing, 0, 0), ...
                         'a struct without Ts');
extra = params;
extra.a_l = 1;
failures += ppfxt_expect_error('ppfxt:unknownField', @() ppfxt_eta_model_exp_ubf29_mex(extra, 0, 0), ...
                         'a field the model does not have');
failures += ppfxt_expect_error('ppfxt:badParams', @() ppfxt_eta_model_exp_ubf29_mex(pv(1:9), 0, 0), ...
                         'a vector of 9 values');
failures += ppfxt_expect_error('ppfxt:usage', @() ppfxt_eta_model_exp_ubf29_mex(pv, 0), 'two arguments');
failures += ppfxt_expect_error('ppfxt:sizeMismatch', @() ppfxt_eta_model_exp_ubf29_mex(pv, [0, 1], [0, 1, 2]), ...
                         't and e1 of different sizes');

if failures
  printf('%d ppfxt_check(s) failed\n', failures);
  exit(1);
end
printf('all model MEX checks passed\n');
