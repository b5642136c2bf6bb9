format: pipetool/scene-1
name: room_0032
cell: 0.1
room: [6.1, 7.4, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.4]
- kind: column
  min: [0.0, 6.8, 0.0]
  max: [0.6, 7.4, 3.4]
- kind: column
  min: [0.0, 3.8, 0.0]
  max: [0.6, 4.4, 3.4]
- kind: column
  min: [5.5, 0.0, 0.0]
  max: [6.1, 0.6, 3.4]
- kind: column
  min: [5.5, 6.8, 0.0]
  max: [6.1, 7.4, 3.4]
- kind: column
  min: [5.5, 3.8, 0.0]
  max: [6.1, 4.4, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [6.1, 0.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 7.0, 2.7]
  max: [6.1, 7.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.4, 7.4, 3.4]
  role: main
- kind: beam
  min: [5.7, 0.0, 2.7]
  max: [6.1, 7.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 3.9, 2.7]
  max: [6.1, 4.3, 3.4]
  role: main
- kind: beam
  min: [0.0, 3.4, 3.1]
  max: [6.1, 3.6, 3.4]
  role: secondary
- kind: beam
  min: [0.0, 5.7, 3.1]
  max: [6.1, 5.9, 3.4]
  role: secondary
pipes:
- id: p1
  start: [6.1, 1.95, 2.25]
  end: [2.75, 7.4, 0.35]
  diameter: 0.1
