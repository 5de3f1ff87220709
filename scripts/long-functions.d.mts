export const LIMIT: number;
export interface FunctionSpan {
  file: string;
  name: string;
  line: number;
  length: number;
  reason: boolean;
}
export function functions(file: string): FunctionSpan[];
export function longFunctions(): FunctionSpan[];
