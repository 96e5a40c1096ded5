# Tests of common/superquadric (explicit list).
