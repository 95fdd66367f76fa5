/** Self-study exercises: reading what a student types, and marking it. */
export {
  MAX_POLYNOMIAL_DEGREE,
  POLYNOMIAL_EXAMPLES,
  ParseError,
  parseNumber,
  parsePolynomial,
  parsePolynomialExact,
  readNumber,
  readPolynomial,
  type NumberReading,
  type PolynomialReading,
} from './parse';
export {
  DECIMAL_TOLERANCE,
  checkMatrix,
  checkPolynomial,
  checkVector,
  score,
  type EntryError,
  type GridNames,
  type MatrixCheck,
  type MatrixMistake,
  type PolynomialCheck,
  type PolynomialMistake,
  type VectorCheck,
  type VectorMistake,
} from './check';
