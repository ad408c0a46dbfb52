/* Declarations of the part of the MATLAB/Octave MEX API (mex.h, matrix.h) that
 * ppfxt_eta_mex.c uses, with MATLAB's documented signatures: enough to compile the generated
 * source in the unit tests (-fsyntax-only). CI builds it against Octave's own mex.h
 * (scripts/ci_install.sh). */
#ifndef PPFXT_TEST_MEX_STUB_H
#define PPFXT_TEST_MEX_STUB_H
#include <stdbool.h>
#include <stddef.h>
typedef struct mxArray_tag mxArray;
typedef size_t mwSize;
typedef size_t mwIndex;
typedef enum { mxUNKNOWN_CLASS, mxDOUBLE_CLASS, mxINT32_CLASS } mxClassID;
typedef enum { mxREAL, mxCOMPLEX } mxComplexity;
bool mxIsDouble(const mxArray* a);
bool mxIsComplex(const mxArray* a);
bool mxIsSparse(const mxArray* a);
bool mxIsChar(const mxArray* a);
bool mxIsStruct(const mxArray* a);
bool mxIsEmpty(const mxArray* a);
int mxGetString(const mxArray* a, char* buf, mwSize len);
int mxGetNumberOfFields(const mxArray* a);
const char* mxGetFieldNameByNumber(const mxArray* a, int n);
mxArray* mxGetFieldByNumber(const mxArray* a, mwIndex i, int n);
size_t mxGetNumberOfElements(const mxArray* a);
mwSize mxGetNumberOfDimensions(const mxArray* a);
const mwSize* mxGetDimensions(const mxArray* a);
size_t mxGetM(const mxArray* a);
size_t mxGetN(const mxArray* a);
double* mxGetPr(const mxArray* a);
void* mxGetData(const mxArray* a);
double mxGetScalar(const mxArray* a);
double mxGetNaN(void);
mxArray* mxCreateNumericArray(mwSize ndim, const mwSize* dims, mxClassID c, mxComplexity f);
mxArray* mxCreateString(const char* s);
void mxDestroyArray(mxArray* a);
void mexErrMsgIdAndTxt(const char* id, const char* fmt, ...);
#endif
