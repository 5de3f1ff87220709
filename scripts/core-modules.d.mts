export function codeOnly(text: string): string;
export function readModules(): Map<string, unknown>;
export function moduleGraph(modules?: Map<string, unknown>): Map<string, Set<string>>;
export function cycles(graph: Map<string, Set<string>>): string[][];
