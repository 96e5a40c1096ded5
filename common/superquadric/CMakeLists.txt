# Sources of common/superquadric (explicit list).
