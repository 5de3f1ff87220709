export function coreSchemaModule(): string;
