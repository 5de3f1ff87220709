export function cliMarkdown(): string;
